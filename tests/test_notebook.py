"""Results and sweep summaries in Jupyter (`_repr_html_`), and the sweep table in pandas."""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
import pytest

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.results.result import Result
from swarm_pymunk.sweep import load_table, run_sweep

TINY = """\
name: tiny
duration: 2.0
physics: {dt: 0.01}
control:
  interactions: [{kind: repulsion, range: 2.0}]
robots:
  count: 6
  radius: 0.3
  start: {kind: uniform, box: [-4, -4, 4, 4]}
shape: {kind: circle, radius: 2.0}
render: {size: [160, 120], fps: 10}
"""


@pytest.fixture(scope="module")
def swept(tmp_path_factory: pytest.TempPathFactory):
    d = tmp_path_factory.mktemp("nb")
    (d / "tiny.yaml").write_text(TINY)
    (d / "s.yaml").write_text(
        "base: tiny.yaml\nparameters: {control.damping: [0.5, 2.0], control.shape_gain: [1, 2]}\n"
        "seeds: 2\n"
    )
    return run_sweep(d / "s.yaml", out=d / "out", workers=1)


def test_a_result_shows_its_figure_metrics_and_saved_video(tmp_path: Path) -> None:
    from swarm_pymunk.render import render_video

    (tmp_path / "t.yaml").write_text(TINY)
    result = simulate(load_scenario(tmp_path / "t.yaml"))
    page = result._repr_html_()
    assert "tiny: completed" in page and 'src="data:image/png;base64,' in page
    assert "<td>coverage</td>" in page and "<video" not in page  # in memory: no video yet
    out = result.save(tmp_path / "run")
    render_video(result, out / "video.mp4")
    loaded = Result.load(out)
    shown = loaded._repr_html_()
    assert '<video controls muted loop src="data:video/mp4;base64,' in shown
    assert f"<td>{loaded.metrics['contacts']}</td>" in shown


def test_a_sweep_summary_shows_itself_and_its_table_loads_in_pandas(swept) -> None:
    page = swept._repr_html_()
    assert "<table>" in page and 'src="data:image/png;base64,' in page
    assert "Sweep s" in page
    df = swept.dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == swept.total == 8
    assert {"control.damping", "control.shape_gain", "coverage", "success"} <= set(df.columns)
    again = load_table(swept.out)
    assert again["run_id"].tolist() == df["run_id"].tolist()


def test_without_pandas_the_message_names_the_extra(swept, monkeypatch) -> None:
    monkeypatch.setitem(sys.modules, "pandas", None)  # `import pandas` raises ImportError
    with pytest.raises(ImportError, match=r"swarm_pymunk\[pandas\]"):
        swept.dataframe()
