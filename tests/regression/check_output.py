#!/usr/bin/env python3
"""Must show 8: a shipped deck runs end to end through the CLI, and its output reads back:
mesh.h5 and every snapshot hold the expected datasets and shapes, fields.xdmf references only
datasets that exist with the dimensions it states and a vertex cell per node (the Polyvertex
topology's connectivity), history.csv and summary.txt are complete, and
no partial file is left. Provenance: summary.txt's code_version is `pdimpact --version`'s, and
deck_as_run.xml is the deck as run (a ParameterList that `pdimpact check` accepts). Units
and names: every dataset carries its "units", the id datasets their "names", the snapshot's
step is an integer. `pdimpact plot` re-makes the run's plots in the deck's units (this SI
deck: mm and m/s; --units us: inches).

usage: check_output.py <pdimpact> <deck> <output directory> <expected snapshots>
"""
import csv
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def main():
    exe, deck, out, snapshots = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True, timeout=600)

    files = os.listdir(out)
    assert not [f for f in files if f.endswith(".partial")], files
    with h5py.File(os.path.join(out, "mesh.h5")) as mesh:
        n = mesh["coordinates"].shape[0]
        assert mesh["coordinates"].shape == (n, 3)
        for name in ("volume", "material", "region"):
            assert mesh[name].shape == (n,), name
    snaps = sorted(f for f in files if f.startswith("snapshot_") and f.endswith(".h5"))
    assert len(snaps) == snapshots + 1, f"{len(snaps)} snapshots, expected {snapshots + 1}"
    times = []
    for s in snaps:
        with h5py.File(os.path.join(out, s)) as f:
            assert f["displacement"].shape == (n, 3) and f["velocity"].shape == (n, 3)
            assert f["damage"].shape == (n,)
            assert 0 <= f["damage"][...].min() and f["damage"][...].max() <= 1
            times.append(float(f.attrs["time"]))
    assert times == sorted(times) and times[0] == 0.0

    grids = ET.parse(os.path.join(out, "fields.xdmf")).getroot().findall(".//Grid[@GridType='Uniform']")
    assert len(grids) == len(snaps)
    # XDMF: an unstructured topology lists its cells' nodes; Polyvertex, one node each.
    for g in grids:
        topology = g.find("Topology")
        assert topology.attrib["TopologyType"] == "Polyvertex", topology.attrib
        assert int(topology.attrib["NumberOfElements"]) == n, topology.attrib
        assert topology.attrib["NodesPerElement"] == "1", topology.attrib
        path, dataset = topology.find("DataItem").text.strip().split(":")
        with h5py.File(os.path.join(out, path)) as f:
            assert np.array_equal(f[dataset][...], np.arange(n)), "vertex cells are not the nodes in order"
    items = 0
    for g in grids:
        for item in g.iter("DataItem"):
            path, dataset = item.text.strip().split(":")
            dims = tuple(int(d) for d in item.attrib["Dimensions"].split())
            with h5py.File(os.path.join(out, path)) as f:
                assert f[dataset].shape == dims, (path, dataset, f[dataset].shape, dims)
            items += 1

    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) >= 2 and "kinetic_energy_J" in rows[0] and "broken_bonds" in rows[0]
    summary = dict(line.split(": ", 1) for line in open(os.path.join(out, "summary.txt")).read().splitlines())
    assert int(summary["nodes"]) == n and int(summary["steps"]) == int(float(rows[-1]["step"]))
    version = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True)
    assert version.stdout.strip() == "pdimpact " + summary["code_version"], (version.stdout, summary)
    as_run = os.path.join(out, "deck_as_run.xml")
    assert ET.parse(as_run).getroot().tag == "ParameterList"
    subprocess.run([exe, "check", as_run], env=env, check=True, stdout=subprocess.DEVNULL,
                   timeout=600)
    with h5py.File(os.path.join(out, "mesh.h5")) as mesh:
        assert mesh["coordinates"].attrs["units"] == "m", dict(mesh["coordinates"].attrs)
        assert mesh["volume"].attrs["units"] == "m^3"
        assert mesh["material"].attrs["names"] == "0 = glass", dict(mesh["material"].attrs)
        assert mesh["region"].attrs["names"] == "0 = plate", dict(mesh["region"].attrs)
    with h5py.File(os.path.join(out, snaps[-1])) as f:
        assert isinstance(f.attrs["step"], np.integer), type(f.attrs["step"])
        assert f["displacement"].attrs["units"] == "m" and f["damage"].attrs["units"] == "1"
    for units, unit in ((None, "mm"), ("us", "in")):
        for png in ("energy.png", "damage.png"):
            if os.path.exists(os.path.join(out, png)):
                os.remove(os.path.join(out, png))
        made = subprocess.run([exe, "plot", out] + (["--units", units] if units else []),
                              capture_output=True, text=True, timeout=300)
        assert made.returncode == 0 and f"units: {unit}," in made.stdout, (made.stdout,
                                                                          made.stderr)
        for png in ("energy.png", "damage.png"):
            with open(os.path.join(out, png), "rb") as f:
                assert f.read(8) == b"\x89PNG\r\n\x1a\n", png
    refused = subprocess.run([exe, "plot", os.path.join(out, "no_such_run")],
                             capture_output=True, text=True, timeout=60)
    assert refused.returncode == 1 and "holds neither a series" in refused.stderr, refused
    print(f"{n} nodes, {len(snaps)} snapshots, {items} XDMF data items verified, "
          f"{len(rows)} history rows; units, names and plots checked")
    print("2 passed, 0 failed")


if __name__ == "__main__":
    main()
