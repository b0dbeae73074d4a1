#!/usr/bin/env python3
"""Fuzz `pdimpact check` with decks mutated from the shipped small ones: random deletions and
duplications of lines, type attributes swapped, units swapped, extreme numbers, truncation.
Every check must end within its time limit with exit status 0 (a valid deck) or 1 (a refused
one, with a message): a crash, a hang or any other status fails the test, printing the seed
and the mutated deck so that the failure reproduces (`--seed S --budget 1`).

Each deck gets Discretization/Memory Limit MiB = 1024 where a mutation leaves none, so that a
mutated spacing or horizon is refused by the memory guard instead of building a model of
gigabytes (what the guard is for).

usage: fuzz_check.py <pdimpact> <work directory> <deck>... [--seed S] [--budget SECONDS]
"""
import os
import random
import re
import subprocess
import sys
import time

UNITS = ["mm", "in", "m", "GPa", "Msi", "kg/m^3", "lb/ft^3", "s", "us", "ms", "m/s", "ft/s", "deg",
         "J/m^2", "N/m", "1/s", "g", "lbf", "furlong", ""]
NUMBERS = ["0", "-1", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "99999999999", "1e30",
           "1e-30", "0.0000001", "abc", "", "3.5.1", "0x10", "1e5000"]
TYPES = ["string", "double", "int", "bool", "strng", "Array(double)"]


def mutate(text, rng):
    lines = text.split("\n")
    for _ in range(rng.randint(1, 3)):
        k = rng.randrange(len(lines))
        kind = rng.choice(["delete", "duplicate", "type", "unit", "number", "truncate", "swap"])
        line = lines[k]
        if kind == "delete":
            del lines[k]
        elif kind == "duplicate":
            lines.insert(k, line)
        elif kind == "type" and 'type="' in line:
            lines[k] = re.sub(r'type="[^"]*"', f'type="{rng.choice(TYPES)}"', line, count=1)
        elif kind == "unit" and 'value="' in line:
            lines[k] = re.sub(r'(value="[^"]*?)\s+[A-Za-z/^0-9-]+"', lambda m: f'{m.group(1)} '
                              f'{rng.choice(UNITS)}"', line, count=1)
        elif kind == "number" and 'value="' in line:
            lines[k] = re.sub(r'(value="[^"]*?)-?[0-9][0-9.e+-]*', lambda m: m.group(1) +
                              rng.choice(NUMBERS), line, count=1)
        elif kind == "truncate":
            lines = lines[:k]
        elif kind == "swap" and len(lines) > 1:
            j = rng.randrange(len(lines))
            lines[k], lines[j] = lines[j], lines[k]
        if not lines:
            break
    return "\n".join(lines)


def main():
    args = sys.argv[1:]
    seed = int(args[args.index("--seed") + 1]) if "--seed" in args else int(time.time())
    budget = float(args[args.index("--budget") + 1]) if "--budget" in args else 45.0
    positional = [a for i, a in enumerate(args)
                  if not a.startswith("--") and (i == 0 or args[i - 1] not in ("--seed", "--budget"))]
    exe, work, decks = positional[0], positional[1], positional[2:]
    os.makedirs(work, exist_ok=True)
    print(f"seed {seed} (rerun: fuzz_check.py ... --seed {seed})", flush=True)
    rng = random.Random(seed)
    sources = []
    for deck in decks:
        text = open(deck).read()
        directory = os.path.dirname(os.path.abspath(deck))
        # Includes keep pointing at the shipped files from the work directory.
        text = re.sub(r'(name="File" type="string" value=")([^"/][^"]*)"',
                      lambda m: m.group(1) + os.path.join(directory, m.group(2)) + '"', text)
        text = text.replace('<ParameterList name="Discretization">',
                            '<ParameterList name="Discretization">\n    <Parameter name="Memory '
                            'Limit MiB" type="int" value="1024"/>', 1)
        sources.append((os.path.basename(deck), text))
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_PROC_BIND="false")
    start, runs, statuses = time.time(), 0, {}
    path = os.path.join(work, "mutated.xml")
    while time.time() - start < budget:
        name, text = rng.choice(sources)
        mutated = mutate(text, rng)
        with open(path, "w") as f:
            f.write(mutated)
        try:
            result = subprocess.run([exe, "check", path], env=env, capture_output=True, text=True,
                                    timeout=60)
            status = result.returncode
        except subprocess.TimeoutExpired:
            status = "timeout"
        runs += 1
        statuses[status] = statuses.get(status, 0) + 1
        if status not in (0, 1) or (status == 1 and "error: " not in result.stderr):
            print(f"FAIL seed {seed}, run {runs}, from {name}: status {status}")
            print(mutated)
            if status != "timeout":
                print(result.stderr[-2000:])
            sys.exit(1)
    print(f"{runs} mutated decks checked in {time.time() - start:.0f} s: statuses {statuses}")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
