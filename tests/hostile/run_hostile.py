#!/usr/bin/python3
"""Hostile-input corpus: replays every case of tests/hostile/cases against the real `pitch`.

    /usr/bin/python3 tests/hostile/run_hostile.py --pitch build/release/pitch [-k REGEX] [-v]

For each case it checks (docs/reliability.md, "Hostile-input corpus"):
  - the exit code (2 bad input, 1 genuine runtime failure), no signal, no sanitizer report;
  - stderr is exactly one line and matches the case's `where` pattern (the offending file and,
    where the input has them, line:column, key path or JSON pointer);
  - it finishes within --timeout seconds (a hang is a failure);
  - no file of the case's sandbox changed (sha256 of every file, type and mode of every entry)
    except inside the command's --out directory when that directory is new (pitch made it).

Cases (see tests/hostile/cases/README.md):
  *.txt   one case per line:  NAME | EXIT | WHERE | SETUP | ARGS [| xfail: REASON]
  *.yaml  one case per file, with header comments  # cmd:  # exit:  # where:  # xfail:
          and optional extra files after lines "#== file NAME".
A case marked xfail that fails counts as XFAIL, one that passes as XPASS; neither fails the run.
Only Python's standard library is used (Debian's /usr/bin/python3).
"""

import argparse
import concurrent.futures
import glob
import hashlib
import json
import os
import re
import resource
import shlex
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
# A case marked xfail is known to fail (often by hanging): it gets this shorter limit so that
# the corpus stays fast while the fixes are pending; without the mark the full limit applies.
XFAIL_TIMEOUT = 2.0
SANITIZED = [False]  # set in main(): whether the pitch binary carries ASan
SANITIZER = re.compile(r"Sanitizer|runtime error:|LeakSanitizer|AddressSanitizer")


class Case:
    def __init__(self, name, origin, exit_code, where, setup, args, xfail, files=None):
        self.name = name
        self.origin = origin  # "file:line" of the case
        self.exit_code = exit_code
        self.where = where
        self.setup = setup  # list of token lists
        self.args = args  # shlex string with placeholders
        self.xfail = xfail
        self.files = files or {}  # name -> text, copied into the case's working directory


# ---------------------------------------------------------------------------- case parsing


def parse_setup(text):
    text = text.strip()
    if not text or text == "-":
        return []
    return [shlex.split(op) for op in text.split(" ; ")]


def parse_line_cases(path):
    cases = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            fields = [x.strip() for x in line.split(" | ")]
            if len(fields) < 5:
                raise SystemExit(f"{path}:{n}: expected NAME | EXIT | WHERE | SETUP | ARGS")
            xfail = None
            if len(fields) > 5:
                extra = " | ".join(fields[5:])
                if not extra.startswith("xfail:"):
                    raise SystemExit(f"{path}:{n}: the sixth field must be 'xfail: REASON'")
                xfail = extra[len("xfail:"):].strip()
            cases.append(Case(fields[0], f"{os.path.relpath(path, SOURCE)}:{n}", int(fields[1]),
                              fields[2], parse_setup(fields[3]), fields[4], xfail))
    return cases


def parse_file_case(path):
    name = os.path.basename(path)
    files = {}
    current = name
    header = {"cmd": "validate {file}", "exit": "2", "where": "", "xfail": None, "setup": ""}
    chunks = {name: []}
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        text = f.read()
    for line in text.splitlines(keepends=True):
        m = re.match(r"#== file (\S+)\s*$", line)
        if m:
            current = m.group(1)
            chunks[current] = []
            continue
        if current == name:
            h = re.match(r"# (cmd|exit|where|xfail|setup): ?(.*)$", line.rstrip("\n"))
            if h:
                header[h.group(1)] = h.group(2)
        chunks[current].append(line)
    for k, v in chunks.items():
        files[k] = "".join(v)
    return Case(os.path.splitext(name)[0], os.path.relpath(path, SOURCE), int(header["exit"]),
                header["where"], parse_setup(header["setup"]), header["cmd"], header["xfail"],
                files)


def load_cases(cases_dir):
    cases = []
    for path in sorted(glob.glob(os.path.join(cases_dir, "*.txt"))):
        cases += parse_line_cases(path)
    for path in sorted(glob.glob(os.path.join(cases_dir, "files", "*"))):
        if os.path.isfile(path):
            cases.append(parse_file_case(path))
    names = [c.name for c in cases]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit(f"duplicate case names: {sorted(dup)}")
    return cases


# ---------------------------------------------------------------------------- fixtures


def run_checked(cmd, cwd, what):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        raise SystemExit(f"fixture {what} failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr}")


def make_fixtures(pitch, base):
    """One small trained run, one checkpointed (interrupted) run and one finished sweep,
    made once and copied into every case that asks for them."""
    fx = os.path.join(base, "fixtures")
    os.makedirs(fx)
    bf = os.path.join(SOURCE, "worlds", "ball_finding_402.yaml")
    cliff = os.path.join(SOURCE, "worlds", "gridworld", "cliff.yaml")
    shutil.copy(bf, os.path.join(fx, "bf.yaml"))
    shutil.copy(os.path.join(SOURCE, "worlds", "msrs_field.yaml"), fx)  # bf.yaml extends it
    shutil.copy(cliff, os.path.join(fx, "grid.yaml"))
    # The trained run: 3 ball-finding episodes, every trajectory recorded, a sparse table.
    run_checked([pitch, "train", "bf.yaml", "--episodes", "3", "--record-episodes", "all",
                 "--set", "learning.table=sparse", "--quiet", "--out", "run"], fx, "train")
    # A gridworld run (greedy path in summary.json, no trajectories).
    run_checked([pitch, "train", "grid.yaml", "--episodes", "20", "--quiet", "--out", "gridrun"],
                fx, "train gridworld")
    # An interrupted run with a checkpoint: SIGINT once the handler is installed.
    ck = subprocess.Popen([pitch, "train", "bf.yaml", "--episodes", "100000", "--set",
                           "learning.table=sparse", "--quiet", "--out", "ck"], cwd=fx,
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 30
    while time.time() < deadline:
        try:
            with open(f"/proc/{ck.pid}/status") as f:
                cgt = [ln for ln in f if ln.startswith("SigCgt:")][0].split()[1]
            if int(cgt, 16) & (1 << (signal.SIGINT - 1)):
                break
        except (OSError, IndexError):
            pass
        time.sleep(0.01)
    time.sleep(0.05)
    ck.send_signal(signal.SIGINT)
    _, err = ck.communicate(timeout=60)
    if ck.returncode != 130 or not os.path.exists(os.path.join(fx, "ck", "checkpoint.json")):
        raise SystemExit(f"fixture checkpointed run failed ({ck.returncode}): {err}")
    # A simulation (snapshots.csv, as the replay reads it).
    run_checked([pitch, "simulate", "msrs_field.yaml", "--seconds", "0.2", "--quiet", "--out",
                 "simrun"], fx, "simulate")
    # A keepaway run (weights.lweights, the binary weights file).
    shutil.copy(os.path.join(SOURCE, "worlds", "keepaway_3v2.yaml"), os.path.join(fx, "ka.yaml"))
    run_checked([pitch, "train", "ka.yaml", "--episodes", "3", "--quiet", "--out", "karun"], fx,
                "train keepaway")
    # A finished sweep: 2 gridworld jobs.
    with open(os.path.join(fx, "sweep.yaml"), "w") as f:
        f.write("name: tiny\nworld: grid.yaml\nset: {training.episodes: 5}\n"
                "vary:\n  algo: {key: learning.algo, values: [sarsa]}\nseeds: [1, 2]\n")
    run_checked([pitch, "sweep", "sweep.yaml", "--jobs", "1", "--quiet", "--out", "sweepdir"], fx,
                "sweep")
    return fx


# ---------------------------------------------------------------------------- sandbox


def snapshot(root):
    """Every entry under root (symlinks not followed): type, mode, and sha256 of files."""
    snap = {}
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        for name in dirnames + filenames:
            p = os.path.join(dirpath, name)
            st = os.lstat(p)
            rel = os.path.relpath(p, root)
            if stat.S_ISREG(st.st_mode):
                h = hashlib.sha256()
                with open(p, "rb") as f:
                    for block in iter(lambda: f.read(1 << 16), b""):
                        h.update(block)
                snap[rel] = ("file", stat.S_IMODE(st.st_mode), st.st_size, h.hexdigest())
            elif stat.S_ISLNK(st.st_mode):
                snap[rel] = ("link", os.readlink(p))
            elif stat.S_ISDIR(st.st_mode):
                snap[rel] = ("dir", stat.S_IMODE(st.st_mode))
            else:
                snap[rel] = ("special", stat.S_IFMT(st.st_mode), stat.S_IMODE(st.st_mode))
    return snap


def expand(text, env):
    for k, v in env.items():
        text = text.replace("{" + k + "}", v)
    return text


def apply_op(op, env):
    """One setup operation on the case's sandbox (paths may hold globs)."""
    args = [expand(a, env) for a in op]
    kind, rest = args[0], args[1:]
    # Paths are relative to the case's working directory; the text arguments of write, append
    # and sub and the target of symlink are not paths to resolve.
    path_args = {"copy": [1], "write": [0], "append": [0], "truncate": [0], "keeplines": [0],
                 "sub": [0], "flip": [0], "json": [0], "rm": [0], "mkdir": [0], "fifo": [0],
                 "symlink": [1], "chmod": [0], "gen": [0]}
    for i in path_args.get(kind, []):
        if i < len(rest):
            rest[i] = os.path.join(env["cwd"], rest[i])

    def paths(pattern):
        found = sorted(glob.glob(pattern))
        if not found:
            raise RuntimeError(f"setup {kind}: nothing matches {pattern}")
        return found

    def unescape(s):
        return s.encode("utf-8", "surrogateescape").decode("unicode_escape").encode("latin-1")

    if kind == "copy":  # copy FIXTURE DEST
        src = os.path.join(env["fixtures"], rest[0])
        (shutil.copytree if os.path.isdir(src) else shutil.copy)(src, rest[1])
    elif kind == "write":  # write PATH TEXT (backslash escapes)
        os.makedirs(os.path.dirname(rest[0]) or ".", exist_ok=True)
        with open(rest[0], "wb") as f:
            f.write(unescape(rest[1]))
    elif kind == "append":  # append PATH TEXT
        for p in paths(rest[0]):
            with open(p, "ab") as f:
                f.write(unescape(rest[1]))
    elif kind == "truncate":  # truncate PATH N  (N < 0: drop -N bytes from the end)
        for p in paths(rest[0]):
            n = int(rest[1])
            size = os.path.getsize(p)
            os.truncate(p, max(0, size + n) if n < 0 else n)
    elif kind == "keeplines":  # keeplines PATH N
        for p in paths(rest[0]):
            with open(p, "rb") as f:
                lines = f.read().splitlines(keepends=True)
            with open(p, "wb") as f:
                f.write(b"".join(lines[: int(rest[1])]))
    elif kind == "sub":  # sub PATH REGEX REPLACEMENT  (first match; error when none)
        for p in paths(rest[0]):
            with open(p, "rb") as f:
                data = f.read()
            # The replacement is a re template: \n, \1 and friends are re's own escapes.
            new, n = re.subn(rest[1].encode(), rest[2].encode(), data, count=1)
            if n == 0:
                raise RuntimeError(f"setup sub: {rest[1]} not found in {p}")
            with open(p, "wb") as f:
                f.write(new)
    elif kind == "flip":  # flip PATH OFFSET  (xor 0x01; negative offsets from the end)
        for p in paths(rest[0]):
            with open(p, "r+b") as f:
                data = bytearray(f.read())
                i = int(rest[1])
                data[i] ^= 0x01
                f.seek(0)
                f.write(data)
    elif kind == "json":  # json PATH /pointer VALUE  (sets a key; VALUE is JSON or 'DELETE')
        for p in paths(rest[0]):
            with open(p) as f:
                doc = json.load(f)
            keys = [k.replace("~1", "/").replace("~0", "~") for k in rest[1].split("/")[1:]]
            obj = doc
            for k in keys[:-1]:
                obj = obj[int(k)] if isinstance(obj, list) else obj[k]
            last = int(keys[-1]) if isinstance(obj, list) else keys[-1]
            if rest[2] == "DELETE":
                del obj[last]
            else:
                obj[last] = json.loads(rest[2])
            with open(p, "w") as f:
                json.dump(doc, f, indent=2)
    elif kind == "rm":
        for p in paths(rest[0]):
            (shutil.rmtree if os.path.isdir(p) and not os.path.islink(p) else os.remove)(p)
    elif kind == "mkdir":
        os.makedirs(rest[0], exist_ok=True)
    elif kind == "fifo":
        os.mkfifo(rest[0])
    elif kind == "symlink":  # symlink TARGET LINK
        os.symlink(rest[0], rest[1])
    elif kind == "chmod":  # chmod PATH OCTAL
        for p in paths(rest[0]):
            os.chmod(p, int(rest[1], 8))
    elif kind == "gen":  # gen PATH KIND N  (generated large inputs)
        with open(rest[0], "w") as f:
            f.write(generate(rest[1], int(rest[2]), env))
    else:
        raise RuntimeError(f"unknown setup operation {kind}")


def generate(kind, n, env):
    """Inputs too large to keep as files."""
    if kind == "deep_map":  # n nested flow maps under an unknown key
        return "name: deep\nfield: " + "{a: " * n + "1" + "}" * n + "\n"
    if kind == "deep_list":
        return "name: deep\nfield: " + "[" * n + "]" * n + "\n"
    if kind == "deep_block":  # n nested block maps
        return "name: deep\n" + "".join("  " * i + f"k{i}:\n" for i in range(n)) + "  " * n + "x: 1\n"
    if kind == "alias_bomb":  # billion laughs: n levels of 10 aliases each
        lines = ["name: bomb", "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
        for i in range(1, n):
            refs = ", ".join([f"*a{i-1}"] * 10)
            lines.append(f"a{i}: &a{i} [{refs}]")
        return "\n".join(lines) + "\n"
    if kind == "extends_chain":  # world_0 extends world_1 ... the last one is a real world
        d = env["cwd"]
        for i in range(n):
            with open(os.path.join(d, f"chain_{i + 1}.yaml"), "w") as f:
                if i + 1 < n:
                    f.write(f"extends: chain_{i + 2}.yaml\n")
                else:
                    f.write("extends: grid.yaml\n")
        return "extends: chain_1.yaml\n"
    if kind == "long_line":
        return "extends: grid.yaml\nname: " + "x" * n + "\n"
    if kind == "many_keys":  # n distinct unknown keys
        return "".join(f"key{i}: {i}\n" for i in range(n))
    raise RuntimeError(f"unknown generator {kind}")


def is_sanitized(binary):
    """Whether `binary` was built with AddressSanitizer (which reserves terabytes of address
    space, so it cannot run under an address-space limit)."""
    with open(binary, "rb") as f:
        return b"__asan_init" in f.read()


def memory_limit(sanitized):
    """The child's setup: no core files and, unless sanitized, 1 GB of address space, so that
    reading /dev/zero cannot exhaust the machine (an allocation failure is then the finding,
    not an out-of-memory kill)."""

    def setup():
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
        if not sanitized:
            resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))

    return setup


def out_dir_of(argv, cwd):
    for i, a in enumerate(argv):
        if a == "--out" and i + 1 < len(argv):
            return os.path.normpath(os.path.join(cwd, argv[i + 1]))
        if a.startswith("--out="):
            return os.path.normpath(os.path.join(cwd, a[len("--out="):]))
    return None


def run_case(case, pitch, fixtures, base, timeout):
    if case.xfail:
        timeout = min(timeout, XFAIL_TIMEOUT)
    """Returns (ok, detail, result) where result has the command, exit code and stderr."""
    root = tempfile.mkdtemp(prefix=re.sub(r"[^A-Za-z0-9_]", "_", case.name) + "-", dir=base)
    # The working directory sits 3 levels down so that path escapes stay inside the snapshot.
    cwd = os.path.join(root, "a", "b", "work")
    os.makedirs(cwd)
    env = {"cwd": cwd, "root": root, "fixtures": fixtures, "source": SOURCE}
    shutil.copy(os.path.join(fixtures, "grid.yaml"), os.path.join(cwd, "grid.yaml"))
    for name in ("bf.yaml", "msrs_field.yaml"):
        shutil.copy(os.path.join(fixtures, name), os.path.join(cwd, name))
    main_file = None
    for name, text in case.files.items():
        with open(os.path.join(cwd, name), "w", encoding="utf-8", errors="surrogateescape") as f:
            f.write(expand(text, env))
        main_file = main_file or name
    env["file"] = main_file or ""
    result = {"args": case.args, "code": None, "stderr": ""}
    try:
        for op in case.setup:
            apply_op(op, env)
    except Exception as e:  # noqa: BLE001 - a broken case is reported, not raised
        return False, f"setup failed: {e}", result
    argv = [expand(a, env) for a in shlex.split(case.args)]
    result["args"] = " ".join(shlex.quote(a) for a in argv)
    out = out_dir_of(argv, cwd)
    out_is_new = out is not None and not os.path.lexists(out)
    before = snapshot(root)
    start = time.time()
    p = subprocess.Popen([pitch] + argv, cwd=cwd, stdin=subprocess.DEVNULL,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True,
                         preexec_fn=memory_limit(SANITIZED[0]))
    try:
        stdout, stderr = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        stdout, stderr = p.communicate()
        result["code"] = "hang"
        result["seconds"] = timeout
        result["stderr"] = stderr.decode("utf-8", "replace")[-300:]
        return False, f"no exit within {timeout:g} s (killed)", result
    elapsed = time.time() - start
    err = stderr.decode("utf-8", "replace")
    result["code"] = p.returncode
    result["stderr"] = err
    result["seconds"] = elapsed
    problems = []
    if p.returncode < 0:
        problems.append(f"killed by signal {-p.returncode}")
    elif p.returncode != case.exit_code:
        problems.append(f"exit {p.returncode}, expected {case.exit_code}")
    if SANITIZER.search(err):
        problems.append("sanitizer report")
    lines = err.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if len(lines) != 1:
        problems.append(f"stderr has {len(lines)} lines, expected 1")
    elif case.where and case.where != "-":
        pattern = expand(case.where, env)
        if not re.search(pattern, lines[0]):
            problems.append(f"stderr does not match /{pattern}/")
    after = snapshot(root)
    changed = []
    out_rel = os.path.relpath(out, root) if out else None
    for k in sorted(set(before) | set(after)):
        if before.get(k) == after.get(k):
            continue
        if out_is_new and out_rel and (k == out_rel or k.startswith(out_rel + os.sep)):
            continue
        what = "new" if k not in before else "removed" if k not in after else "changed"
        changed.append(f"{what} {k.replace(os.path.join('a', 'b', 'work') + os.sep, '')}")
    if changed:
        more = f" (+{len(changed) - 4} more)" if len(changed) > 4 else ""
        problems.append("touched: " + ", ".join(changed[:4]) + more)
    shutil.rmtree(root, ignore_errors=True)
    return not problems, "; ".join(problems), result


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pitch", default=os.path.join(SOURCE, "build", "release", "pitch"))
    ap.add_argument("--cases", default=os.path.join(HERE, "cases"))
    ap.add_argument("-k", "--filter", help="only cases whose name matches this regex")
    ap.add_argument("--timeout", type=float, default=20.0, help="hang limit per case (s)")
    ap.add_argument("--jobs", type=int, default=4,
                    help="cases run at once (most wait on I/O or on a hang limit)")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every case")
    ap.add_argument("--json", help="write every case's result to this file")
    args = ap.parse_args()
    pitch = os.path.abspath(args.pitch)
    if not os.access(pitch, os.X_OK):
        raise SystemExit(f"no pitch binary at {pitch}")
    SANITIZED[0] = is_sanitized(pitch)
    cases = load_cases(args.cases)
    if args.filter:
        cases = [c for c in cases if re.search(args.filter, c.name)]
    base = tempfile.mkdtemp(prefix="pitch-hostile-")
    try:
        fixtures = make_fixtures(pitch, base)
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            futures = [pool.submit(run_case, c, pitch, fixtures, base, args.timeout)
                       for c in cases]
            results = [f.result() for f in futures]
    finally:
        shutil.rmtree(base, ignore_errors=True)
    counts = {"PASS": 0, "FAIL": 0, "XFAIL": 0, "XPASS": 0}
    report = []
    for case, (ok, detail, res) in zip(cases, results):
        verdict = ("XPASS" if ok else "XFAIL") if case.xfail else ("PASS" if ok else "FAIL")
        counts[verdict] += 1
        report.append({"name": case.name, "origin": case.origin, "verdict": verdict,
                       "detail": detail, "expected": case.exit_code, "xfail": case.xfail,
                       "args": res["args"], "code": res["code"],
                       "stderr": res["stderr"].strip(), "seconds": res.get("seconds")})
        if verdict != "PASS" or args.verbose:
            print(f"{verdict:5} {case.name} ({case.origin})" + (f": {detail}" if detail else ""))
            if verdict in ("FAIL", "XFAIL") or args.verbose:
                print(f"      pitch {res['args']}")
                print(f"      exit {res['code']}, stderr: "
                      + res["stderr"].strip().replace("\n", "\n              ")[:600])
            if case.xfail and verdict == "XFAIL" and args.verbose:
                print(f"      xfail: {case.xfail}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    passed = counts["PASS"] + counts["XPASS"]
    print(f"{len(cases)} cases: {counts['PASS']} PASS, {counts['XPASS']} XPASS, "
          f"{counts['XFAIL']} XFAIL, {counts['FAIL']} FAIL")
    print(f"{passed} passed, {counts['FAIL'] + counts['XFAIL']} failed "
          f"({counts['XFAIL']} of them known: xfail)")
    return 1 if counts["FAIL"] else 0


if __name__ == "__main__":
    sys.exit(main())
