# The documentation site: `pip install '.[docs]' && mkdocs serve` (or `mkdocs build --strict`).
# tests/test_docs.py builds it strictly, so a broken link or anchor, a page left out of the
# navigation or an API name that no longer exists fails the suite.
site_name: swarm_pymunk
site_description: >-
  Decentralized shape-generation controllers (Hsieh, Kumar & Chaimowicz 2008) on pymunk robots
docs_dir: docs
strict: true
# user-doc text other branches leave for the integrator to place; never part of the site
exclude_docs: |
  _incoming/
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]  # the package of this tree, not an installed copy
          options:
            docstring_style: google
            docstring_options:
              # Google-style groups such as `radii, masses: (N,) arrays` are the house style
              warn_unknown_params: false
              warn_missing_types: false
            show_submodules: true  # every module of a part, whatever it is called
            show_root_heading: true
            show_source: false
            members_order: source
            filters: ["!^_"]
nav:
  - Home: index.md
  - Using it:
      - Scenario files: scenario-files.md
      - Scenario reference: scenarios.md
      - Command line: cli.md
      - Python API and result files: results.md
      - Shapes: shapes.md
      - Moving boundaries: moving.md
      - Videos and figures: render.md
      - Sweeps: sweeps.md
      - Atlas: atlas.md
      - Regression plugin: regression.md
  - The model:
      - Equations and physics: model.md
      - Robots: robots.md
      - Localisation: localisation.md
  - The project:
      - Design: design.md
      - Performance: performance.md
      - Reliability: reliability.md
      - Testing: testing.md
      - Changelog: changelog.md
  - API reference:
      - swarm_pymunk: api/index.md
      - swarm_pymunk.testing: api/testing.md
      - Parts:
          - input: api/input.md
          - schema: api/schema.md
          - shapes: api/shapes.md
          - laws: api/laws.md
          - robots: api/robots.md
          - engine: api/engine.md
          - run: api/run.md
          - results: api/results.md
          - render: api/render.md
          - sweep: api/sweep.md
          - atlas: api/atlas.md
