#!/usr/bin/env python3
"""CLI-level fuzz of `rotoraero modes` and `rotoraero trim` on mutated shipped cases.

Each run mutates one case of cases/ (a value replaced by a hostile one, a line deleted
or duplicated, bytes of invalid UTF-8 inserted, the text truncated, or a hostile --set
or option added) and checks the contract of docs/user-guide.md:
  - the exit status is 0, 1 or 2 (3 is an internal error, a signal is a crash);
  - no sanitizer report, assertion or uncaught exception on stderr;
  - status 2: the last line of stderr is a one-line "rotoraero: error: ..." and stdout is empty;
  - status 0 from modes: every printed frequency is finite and not negative.
Deterministic for a given --seed. Exit 1 with the failing command lines on a finding.
  python3 scripts/cli_fuzz.py BINARY [--count N] [--seed S]
"""
import argparse
import os
import random
import re
import subprocess
import sys
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
HOSTILE = ["0", "-1", "1e-300", "1e308", "-1e308", "1e-10", "1e12", "nan", "inf", "-inf",
           "1e-160", "4.9e-324", "9223372036854775807", "-9223372036854775808", "\"text\"",
           "true", "[]", "[0, 1e-300, 1]", "{x = [0, 1], value = [1e308, 1e-308]}",
           "{x = [0, 0.5, 1], value = [1, 0, 1]}", "0.5", "100", "1e6", "1e-3"]
OPTIONS = [["--collective", "nan"], ["--collective", "45"], ["--collective", "-1e308"],
           ["--mu", "nan"], ["--mu", "1e-25"], ["--mu", "0.45"], ["--mu", "1"],
           ["--format", "json"], ["--count", "0"], ["--count", "100000"]]
KEYS = ["blade.mass", "blade.EI_flap", "blade.EI_lag", "blade.GJ", "blade.km1", "blade.km2",
        "blade.x_I", "blade.nodes", "blade.targets.flap1", "blade.targets.lag1",
        "blade.targets.torsion1", "rotor.lock_number", "rotor.thrust_coefficient",
        "rotor.flat_plate_area", "flight.mu", "solution.modes", "case.name", "blade.chord",
        "blade.root_offset", "blade.precone_deg", "trim.max_iterations", "model.type"]
BAD_STDERR = re.compile(r"AddressSanitizer|LeakSanitizer|runtime error:|internal error|"
                        r"terminate called|Assertion|Segmentation")
NUMBER_LINE = re.compile(r"^\s+\d+\s+\S+\s+(\S+)\s")


def mutate(rng, text):
    lines = text.split(b"\n")
    kind = rng.randrange(7)
    if kind <= 2:  # replace a value
        idx = [i for i, l in enumerate(lines) if b"=" in l and not l.lstrip().startswith(b"#")]
        if idx:
            i = rng.choice(idx)
            key = lines[i].split(b"=", 1)[0]
            lines[i] = key + b"= " + rng.choice(HOSTILE).encode()
    elif kind == 3 and lines:
        del lines[rng.randrange(len(lines))]
    elif kind == 4 and lines:
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
    elif kind == 5:
        i = rng.randrange(len(lines))
        lines[i] = lines[i] + bytes(rng.choice([b"\xff", b"\xc3", b"\xed\xa0\x80", b"\x00",
                                                 b"\x1b[31m", b"\"", b"[", b"{"]))
    else:
        data = b"\n".join(lines)
        return data[: rng.randrange(len(data) + 1)]
    return b"\n".join(lines)


def check(cmd, proc):
    err = proc.stderr.decode("utf-8", "replace")
    out = proc.stdout.decode("utf-8", "replace")
    if proc.returncode not in (0, 1, 2):
        return f"exit status {proc.returncode}"
    if BAD_STDERR.search(err):
        return "crash report on stderr"
    if proc.returncode == 2:
        last = err.rstrip("\n").split("\n")[-1]
        if not last.startswith("rotoraero: error: "):
            return "exit 2 without a one-line 'rotoraero: error:'"
        if out:
            return "exit 2 with output on stdout"
    if proc.returncode == 0 and cmd[1] == "modes" and "--format" not in cmd:
        for line in out.split("\n"):
            m = NUMBER_LINE.match(line)
            if m:
                f = float(m.group(1))
                if f != f or f in (float("inf"), float("-inf")) or f < 0:
                    return f"modes printed frequency {m.group(1)}"
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--count", type=int, default=150, help="runs per command")
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    cases = [os.path.join(ROOT, "cases", f) for f in sorted(os.listdir(os.path.join(ROOT, "cases")))
             if f.endswith(".toml")]
    texts = {c: open(c, "rb").read() for c in cases}
    findings = []
    counts = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in range(2 * a.count):
            command = "modes" if n % 2 == 0 else "trim"
            # trim needs air and the elastic blade: the inplane baselines
            src = rng.choice([c for c in cases if "inplane" in c or command == "modes"
                              and "rigid" not in c])
            path = os.path.join(tmp, f"m{n}.toml")
            data = texts[src]
            for _ in range(rng.randrange(1, 3)):
                data = mutate(rng, data)
            with open(path, "wb") as f:
                f.write(data)
            cmd = [a.binary, command, path]
            if rng.random() < 0.3:
                cmd += ["--set", f"{rng.choice(KEYS)}={rng.choice(HOSTILE)}"]
            if rng.random() < 0.3:
                opt = rng.choice(OPTIONS)
                if command == "trim" and opt[0] in ("--collective", "--count"):
                    opt = ["--mu", "0.3"]
                if command == "modes" and opt[0] == "--mu":
                    opt = ["--collective", "8"]
                cmd += opt
            try:
                proc = subprocess.run(cmd, capture_output=True, timeout=a.timeout)
            except subprocess.TimeoutExpired:
                findings.append((cmd, "timeout", data))
                continue
            counts[proc.returncode] = counts.get(proc.returncode, 0) + 1
            why = check(cmd, proc)
            if why:
                findings.append((cmd, why + ": " + proc.stderr.decode("utf-8", "replace")[-300:],
                                 data))
    print(f"cli_fuzz: {2 * a.count} runs (seed {a.seed}), exit statuses "
          + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))
    for cmd, why, data in findings:
        print("FINDING:", " ".join(cmd[1:2] + cmd[3:]), "->", why)
        print("  case file:", data[:2000])
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
