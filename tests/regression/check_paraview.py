#!/usr/bin/env python3
"""fields.xdmf in ParaView's own readers: a deck is run through the CLI, then pvpython opens
its fields.xdmf with the Xdmf3 readers ("Xdmf3 Reader S", "Xdmf3 Reader T") and the legacy
"Xdmf Reader", and each must give one vertex cell per node, every snapshot as a time step and
the node fields as point arrays (the Xdmf3 readers draw nothing from a Polyvertex topology
without connectivity). Skipped (exit 77) where pvpython is not installed (Debian: paraview,
python3-paraview).

usage: check_paraview.py <pdimpact> <deck> <output directory> <expected snapshots>
"""
import os
import shutil
import subprocess
import sys
import tempfile

PROBE = r"""
import sys
from paraview import simple
path = sys.argv[1]
for reader in ("Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"):
    source = getattr(simple, reader)(**{"FileNames" if reader == "XDMFReader" else "FileName": [path]})
    source.UpdatePipeline(time=source.TimestepValues[-1] if source.TimestepValues else 0.0)
    info = source.GetDataInformation()
    arrays = sorted(source.PointData.keys())
    print(reader, info.GetNumberOfPoints(), info.GetNumberOfCells(), len(source.TimestepValues),
          ",".join(arrays))
"""


def main():
    exe, deck, out, snapshots = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    pvpython = shutil.which("pvpython")
    if pvpython is None:
        print("SKIP: pvpython not installed (Debian: paraview python3-paraview)")
        sys.exit(77)
    launch = [pvpython, "--force-offscreen-rendering"]
    if shutil.which("xvfb-run") and not os.environ.get("DISPLAY"):
        launch = ["xvfb-run", "-a"] + launch
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as hello:
        hello.write("from paraview import simple\nprint('paraview', simple.GetParaViewVersion())\n")
    started = subprocess.run(launch + [hello.name], capture_output=True, text=True, timeout=300)
    os.unlink(hello.name)
    if started.returncode != 0 or "paraview" not in started.stdout:
        print("SKIP: pvpython does not start here:", (started.stderr or started.stdout)[-500:])
        sys.exit(77)
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True, timeout=600,
                   stdout=subprocess.DEVNULL)
    import h5py
    with h5py.File(os.path.join(out, "mesh.h5")) as mesh:
        nodes = mesh["coordinates"].shape[0]
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as probe:
        probe.write(PROBE)
    done = subprocess.run(launch + [probe.name, os.path.join(out, "fields.xdmf")],
                          capture_output=True, text=True, timeout=300)
    os.unlink(probe.name)
    lines = [l.split() for l in done.stdout.splitlines() if l.startswith(("Xdmf", "XDMF"))]
    assert done.returncode == 0 and len(lines) == 3, (done.returncode, done.stdout, done.stderr)
    for reader, points, cells, times, arrays in lines:
        print(f"{reader}: {points} points, {cells} cells, {times} time steps, arrays {arrays}")
        assert int(points) == nodes and int(cells) == nodes, f"{reader}: {nodes} nodes expected"
        assert int(times) == snapshots + 1, f"{reader}: {snapshots + 1} time steps expected"
        assert {"damage", "displacement", "velocity"} <= set(arrays.split(",")), arrays
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
