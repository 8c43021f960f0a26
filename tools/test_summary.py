#!/usr/bin/env python3
"""Counts the test cases of every JUnit XML file under a results folder.

Prints the failed cases, then one line `N passed, N failed[, N skipped]`; exits 1 when any
case failed or errored, or when no test ran at all.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def cases_of(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return [(os.path.basename(path), "failed", f"unreadable result file: {e}")]
    out = []
    for case in root.iter("testcase"):
        name = f"{case.get('classname', '')}.{case.get('name', '')}"
        if case.find("failure") is not None or case.find("error") is not None:
            node = case.find("failure")
            if node is None:
                node = case.find("error")
            out.append((name, "failed", (node.get("message") or node.text or "").strip()[:300]))
        elif case.find("skipped") is not None:
            out.append((name, "skipped", ""))
        else:
            out.append((name, "passed", ""))
    # A suite that reports errors without test cases (a crashed rostest) counts as one failure.
    if not out and int(root.get("errors", 0) or 0) + int(root.get("failures", 0) or 0) > 0:
        out.append((os.path.basename(path), "failed", "suite failed without test cases"))
    return out


def main():
    folder = sys.argv[1]
    counts = {"passed": 0, "failed": 0, "skipped": 0}
    failed = []
    for path in sorted(glob.glob(os.path.join(folder, "**", "*.xml"), recursive=True)):
        for name, state, msg in cases_of(path):
            counts[state] += 1
            if state == "failed":
                failed.append((os.path.relpath(path, folder), name, msg))
    for path, name, msg in failed:
        print(f"FAILED {name} ({path}): {msg}")
    line = f"{counts['passed']} passed, {counts['failed']} failed"
    if counts["skipped"]:
        line += f", {counts['skipped']} skipped"
    print(line)
    total = sum(counts.values())
    sys.exit(1 if counts["failed"] or total == 0 else 0)


if __name__ == "__main__":
    main()
