#!/usr/bin/env python3
"""`pdimpact check` for people: the derived values first, then one parameter a line with the
values the deck did not set marked '*', no raw XML; `--xml` gives the Teuchos XML with
isDefault="true" exactly on those; a --set value is the deck's, not a default.

usage: check_check_report.py <pdimpact> <deck>   (a deck that sets Grid Spacing and leaves
                                                  Discretization/Memory Limit MiB defaulted)
"""
import os
import re
import subprocess
import sys


def check(exe, deck, *extra):
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_PROC_BIND="false")
    done = subprocess.run([exe, "check", deck, *extra], env=env, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout


def line_of(report, name):
    found = [line for line in report.splitlines() if re.match(rf"^[* ] +{re.escape(name)}  ", line)]
    assert len(found) == 1, f"one line for {name!r} expected, got {found}"
    return found[0]


def main():
    exe, deck = sys.argv[1:3]
    report = check(exe, deck)
    assert "<Parameter" not in report, "raw XML in the report"
    assert report.index("Derived values") < report.index("Parameters as run"), "derived values last"
    assert line_of(report, "Memory Limit MiB").startswith("*"), "a default not marked"
    assert line_of(report, "Grid Spacing").startswith(" "), "a deck value marked as default"
    assert not re.search(r"\d\.\d{12,}", report), "doubles in their 17-digit form"
    overridden = check(exe, deck, "--set", "Discretization/Memory Limit MiB=4000")
    line = line_of(overridden, "Memory Limit MiB")
    assert line.startswith(" ") and line.endswith(" 4000"), f"--set value shown as {line!r}"
    xml = check(exe, deck, "--xml")
    assert re.search(r'isDefault="true"[^>]*name="Memory Limit MiB"', xml), "XML default flag"
    assert re.search(r'isDefault="false"[^>]*name="Grid Spacing"', xml), "XML deck flag"
    assert "Derived values" not in xml, "--xml prints the XML only"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
