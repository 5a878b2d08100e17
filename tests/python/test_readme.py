"""The README's Python examples are real output: its `pycon` session runs as a doctest, and the
example script prints what the README shows under it and draws the plot the README shows."""

import doctest
import os
import re
import subprocess
import sys

from conftest import ROOT

README = (ROOT / "README.md").read_text()
EXAMPLE = "examples/python/payload_and_front.py"


def test_the_session_runs_as_shown(armcap):
    session = re.search(r"```pycon\n(.*?)```", README, re.S).group(1)
    test = doctest.DocTestParser().get_doctest(session, {}, "README.md", "README.md", 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0 and result.attempted == len(test.examples) > 10


def test_the_example_prints_and_draws_what_the_readme_shows(tmp_path):
    shown = re.search(r"\$ PYTHONPATH=build/python /usr/bin/python3 " + re.escape(EXAMPLE) +
                      r"\n(.*?)```", README, re.S).group(1)
    done = subprocess.run([sys.executable, EXAMPLE, str(tmp_path)], cwd=ROOT, env=os.environ,
                          capture_output=True, text=True, check=True)
    assert done.stdout.replace(str(tmp_path), "reports/python") == shown
    plot = "sainsmart_servos_front.svg"
    assert (tmp_path / plot).read_bytes() == (ROOT / "reports" / "python" / plot).read_bytes()
