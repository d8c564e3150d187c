"""docs/python.md's examples run: every ```python block of the page, in order, as one program
(the control-design example checks its own results with asserts)."""
import pathlib
import re

from conftest import SOURCE_DIR


def test_python_md_examples_run(capsys):
    text = (pathlib.Path(SOURCE_DIR) / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 5
    namespace = {"__name__": "docs_python_md"}
    exec(compile("\n".join(blocks), "docs/python.md", "exec"), namespace)
    out = capsys.readouterr().out
    assert "in per deg/s" in out
    assert "builtin:uh60a rotor.omega" in out
    assert 0.0 < namespace["K"] < 0.5
