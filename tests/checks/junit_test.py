"""`pitch check --junit`: the XML has the JUnit schema's required elements and attributes (the
Ant junit.xsd: testsuites > testsuite (name, tests, failures, errors, time, timestamp,
hostname, id, package) > properties, testcase (name, classname, time), system-out,
system-err), its counts agree with pitch's own lines, and a failure carries the measured value.
Run by ctest: junit_test.py PITCH_BINARY SOURCE_DIR WORK_DIR."""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

pitch, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = os.path.join(work, "c.yaml")
world = os.path.join(source, "worlds", "ball_finding_402.yaml")
with open(checks, "w") as f:
    f.write(f"""checks:
  - name: holds
    world: {world}
    set: {{training.episodes: 8}}
    seeds: [1, 2, 3]
    expect:
      - {{figure: successes, at_least: 1}}
      - {{figure: successes, interval_low_at_least: 1}}
  - name: fails
    world: {world}
    set: {{training.episodes: 8}}
    seeds: [1, 2]
    expect:
      - {{figure: successes, at_most: 0}}
      - {{figure: greedy_steps, at_least: 0}}
""")
junit = os.path.join(work, "junit.xml")
run = subprocess.run([pitch, "check", checks, "--quiet", "--jobs", "2", "--out",
                      os.path.join(work, "out"), "--junit", junit],
                     capture_output=True, text=True)
assert run.returncode == 1, (run.returncode, run.stdout, run.stderr)
lines = [l for l in run.stdout.splitlines() if l.startswith(("PASS ", "FAIL "))]

root = ET.parse(junit).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert [s.get("name") for s in suites] == ["holds", "fails"], suites
total = failures = 0
for s in suites:
    for attr in ("name", "tests", "failures", "errors", "time", "timestamp", "hostname", "id",
                 "package"):
        assert s.get(attr) is not None, (s.get("name"), attr)
    float(s.get("time"))
    tags = [c.tag for c in s]
    assert tags[0] == "properties" and tags[-2:] == ["system-out", "system-err"], tags
    assert set(tags[1:-2]) == {"testcase"}, tags
    cases = s.findall("testcase")
    assert int(s.get("tests")) == len(cases)
    failed = [c for c in cases if c.find("failure") is not None]
    assert int(s.get("failures")) == len(failed)
    for c in cases:
        for attr in ("name", "classname", "time"):
            assert c.get(attr) is not None, attr
        assert c.get("classname") == s.get("name")
    for c in failed:
        f = c.find("failure")
        assert f.get("message").startswith("measured "), f.get("message")
        assert f.get("type") == "expectation"
    total += len(cases)
    failures += len(failed)
assert int(root.get("tests")) == total == len(lines) == 4, (total, lines)
assert int(root.get("failures")) == failures == sum(l.startswith("FAIL ") for l in lines) == 1

# The failing case is the one pitch named, with the value it measured.
fails = suites[1].findall("testcase")
assert fails[0].get("name") == "successes <= 0 in every seed (2)", fails[0].get("name")
message = fails[0].find("failure").get("message")
assert message == "measured holds in 0 of 2 seeds; bound at least 2", message
assert "seed 1: successes = " in fails[0].find("failure").text
assert fails[1].find("failure") is None
print("junit ok:", total, "test cases,", failures, "failure")
