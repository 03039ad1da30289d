"""`pitch check --junit`: the XML validates against the Ant/Jenkins JUnit schema
(tests/check/junit.xsd, with `xmllint --schema` of Debian's libxml2-utils), a JUnit consumer
(junitparser, Debian's python3-junitparser) reads back the suites, cases, failures and
per-testcase times, its counts agree with pitch's own lines, a failure carries the measured
value, and a drift (`allow: equal_cost`) passes with its note in the suite's properties and
system-out. Run by ctest: junit_test.py PITCH_BINARY SOURCE_DIR WORK_DIR."""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

from junitparser import Failure, JUnitXml

pitch, source, work = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
checks = os.path.join(work, "c.yaml")
world = os.path.join(source, "worlds", "ball_finding_402.yaml")
# The drift's golden: seed 1's greedy path at the world's alpha (0.5) after 40 episodes; at
# alpha 0.7 the path takes another route of the same 17 decisions.
record = os.path.join(work, "record.yaml")
with open(record, "w") as f:
    f.write(f"""checks:
  - name: drifts
    world: {world}
    set: {{training.episodes: 40}}
    seeds: [1]
    expect:
      - {{golden_path: "g_s{{seed}}.path"}}
""")
run = subprocess.run([pitch, "check", record, "--quiet", "--update-golden", "--out",
                      os.path.join(work, "rec")], capture_output=True, text=True)
assert run.returncode == 0, (run.returncode, run.stdout, run.stderr)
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
  - name: drifts
    world: {world}
    set: {{training.episodes: 40, learning.alpha: 0.7}}
    seeds: [1]
    expect:
      - {{golden_path: "g_s{{seed}}.path", allow: equal_cost}}
""")
junit = os.path.join(work, "junit.xml")
run = subprocess.run([pitch, "check", checks, "--quiet", "--jobs", "2", "--out",
                      os.path.join(work, "out"), "--junit", junit],
                     capture_output=True, text=True)
assert run.returncode == 1, (run.returncode, run.stdout, run.stderr)
lines = [l for l in run.stdout.splitlines() if l.startswith(("PASS ", "FAIL ", "DRIFT "))]
drift_lines = [l for l in lines if l.startswith("DRIFT ")]
assert len(drift_lines) == 1 and "no worse: reaches the ball in 17 decisions" in drift_lines[0], lines

# Valid against the Ant/Jenkins JUnit schema.
xsd = os.path.join(source, "tests", "check", "junit.xsd")
lint = subprocess.run(["xmllint", "--noout", "--schema", xsd, junit], capture_output=True,
                      text=True)
assert lint.returncode == 0, (lint.returncode, lint.stderr)
# The schema is strict where the old output was not: attributes on <testsuites> are refused.
with open(junit) as f:
    loose = f.read().replace("<testsuites>", '<testsuites name="pitch check" tests="1">')
loose_file = os.path.join(work, "loose.xml")
with open(loose_file, "w") as f:
    f.write(loose)
assert subprocess.run(["xmllint", "--noout", "--schema", xsd, loose_file],
                      capture_output=True).returncode != 0

# Read back by a JUnit consumer, as a CI system's test view reads it.
consumed = JUnitXml.fromfile(junit)
suites_read = {s.name: s for s in consumed}
assert sorted(suites_read) == ["drifts", "fails", "holds"], sorted(suites_read)
assert suites_read["holds"].tests == 2 and suites_read["holds"].failures == 0
assert suites_read["fails"].tests == 2 and suites_read["fails"].failures == 1
assert suites_read["drifts"].tests == 1 and suites_read["drifts"].failures == 0
for s in consumed:
    times = [c.time for c in s]
    # Every case carries its share of the check's training time; the suite's is their sum.
    assert all(t > 0 for t in times), (s.name, times)
    assert abs(sum(times) - s.time) < 0.002 * len(times), (s.name, times, s.time)
    for c in s:
        failed = [r for r in c.result if isinstance(r, Failure)]
        assert (c.name == "successes <= 0 in every seed (2)") == bool(failed), c.name
drift_props = {p.name: p.value for p in suites_read["drifts"].properties()}
assert any(k.startswith("drift.") and "no worse" in v for k, v in drift_props.items()), drift_props

root = ET.parse(junit).getroot()
assert root.tag == "testsuites", root.tag
suites = root.findall("testsuite")
assert [s.get("name") for s in suites] == ["holds", "fails", "drifts"], suites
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
assert not root.attrib, root.attrib  # the schema's <testsuites> has no attributes
assert total == len(lines) == 5, (total, lines)
assert failures == sum(l.startswith("FAIL ") for l in lines) == 1

# The failing case is the one pitch named, with the value it measured.
fails = suites[1].findall("testcase")
assert fails[0].get("name") == "successes <= 0 in every seed (2)", fails[0].get("name")
message = fails[0].find("failure").get("message")
assert message == "measured holds in 0 of 2 seeds; bound at least 2", message
assert "seed 1: successes = " in fails[0].find("failure").text
assert fails[1].find("failure") is None
# The drift's lines, image included, in its suite's system-out.
drift_out = suites[2].find("system-out").text
assert "DRIFT drifts: greedy path equals golden g_s1.path" in drift_out, drift_out
assert "image: " in drift_out, drift_out
print("junit ok:", total, "test cases,", failures, "failure, 1 drift; valid against", xsd)
