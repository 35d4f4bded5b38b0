"""What a run leaves: the `Result`, its metrics, the result directory, the trajectory store.

The record, its final metrics and per-frame series, the directory with its manifest, the
chunked store and its lazy reader. Imports `errors`, `version`, `schema`, `input` (to
re-read a saved scenario) and `shapes` (metrics measure against ∂S); never the engine, a
run's loop or rendering (the package's face registers the notebook view with
`result.show_html_with`).
"""
