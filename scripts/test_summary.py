#!/usr/bin/python3
"""Summarises the JUnit XML files that catkin's run_tests leaves, for ./wheelchair test.

Prints each failing test case with the last lines of its failure message (so that a CI log says
why, not only what), and ends with the line 'N passed, N failed' (', N skipped').
Exit status 1 when anything failed or no test ran at all.
"""
import pathlib
import sys
import xml.etree.ElementTree as ET


MESSAGE_LINES = 12  # the end of a failure's message and traceback, where the assertion is


def failure_lines(case):
    node = case.find("failure")
    if node is None:
        node = case.find("error")
    text = "\n".join(part for part in (node.get("message", ""), node.text or "") if part.strip())
    return [line for line in text.splitlines() if line.strip()][-MESSAGE_LINES:]


def main(results_dir):
    root = pathlib.Path(results_dir)
    passed, failed, skipped = 0, [], 0
    files = sorted(root.rglob("*.xml")) if root.is_dir() else []
    for xml_file in files:
        try:
            tree = ET.parse(xml_file)
        except ET.ParseError as exc:
            failed.append(f"{xml_file.name}: unreadable result file ({exc})")
            continue
        # rostest-*.xml wraps the test node's own results (rosunit-*.xml): count the wrapper
        # only when it failed (the node crashed, timed out, or wrote nothing).
        wrapper = xml_file.name.startswith("rostest-")
        cases = tree.getroot().iter("testcase")
        found = False
        for case in cases:
            found = True
            name = f"{case.get('classname', '')}.{case.get('name', '')}"
            if case.find("failure") is not None or case.find("error") is not None:
                failed.append((f"{xml_file.stem}: {name}", failure_lines(case)))
            elif wrapper:
                continue
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
        if not found:
            failed.append((f"{xml_file.stem}: no test case recorded (the test did not run or crashed)", []))
    for item, lines in failed:
        print(f"FAILED {item}")
        for line in lines:
            print(f"    {line}")
    line = f"{passed} passed, {len(failed)} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(f"wheelchair_nav tests: {len(files)} result files")
    print(line)
    return 1 if failed or passed == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/test_results"))
