#!/usr/bin/env python3
"""Runs catkin_lint on every package under SRC and writes one JUnit test case per package."""
import os
import subprocess
import sys
from xml.sax.saxutils import escape


def main():
    out, src = sys.argv[1], sys.argv[2]
    cases = []
    for pkg in sorted(os.listdir(src)):
        path = os.path.join(src, pkg)
        if not os.path.isfile(os.path.join(path, "package.xml")):
            continue
        proc = subprocess.run(["catkin_lint", "-W2", "--strict", "--package-path", src, path],
                              capture_output=True, text=True)
        text = (proc.stdout + proc.stderr).strip()
        ok = proc.returncode == 0
        print(f"catkin_lint {pkg}: {'ok' if ok else 'FAILED'}")
        if not ok:
            print(text)
        cases.append((pkg, ok, text))
    failures = sum(1 for _, ok, _ in cases if not ok)
    with open(out, "w") as f:
        f.write(f'<testsuite name="catkin_lint" tests="{len(cases)}" failures="{failures}" errors="0">\n')
        for pkg, ok, text in cases:
            f.write(f'  <testcase classname="catkin_lint" name="{pkg}">')
            if not ok:
                f.write(f'<failure message="catkin_lint found problems">{escape(text)}</failure>')
            f.write("</testcase>\n")
        f.write("</testsuite>\n")


if __name__ == "__main__":
    main()
