"""The manual's Python examples (docs/python.md) are real output: its `pycon` session runs as a doctest, and the
example script prints what the page shows under it and draws the plot the README shows."""

import doctest
import os
import re
import subprocess
import sys

from conftest import ROOT

README = (ROOT / "docs" / "python.md").read_text()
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


def github_anchor(heading):
    """The anchor GitHub gives a heading: lower case, punctuation dropped, spaces as hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_every_link_of_the_manual_leads_somewhere():
    # The README and every page of docs/: each relative link names a file of the repository,
    # and each #anchor a heading of the page it points to.
    pages = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
    checked = 0
    for page in pages:
        text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"^[a-z]+:", target):
                continue
            path, _, anchor = target.partition("#")
            linked = (page.parent / path).resolve() if path else page
            assert linked.exists(), f"{page.name}: {target}"
            if anchor:
                headings = re.findall(r"^#+ (.*)$", re.sub(r"```.*?```", "", linked.read_text(),
                                                          flags=re.S), re.M)
                assert anchor in {github_anchor(h) for h in headings}, f"{page.name}: {target}"
            checked += 1
    assert checked > 90
