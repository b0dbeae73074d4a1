#!/usr/bin/env python3
"""fields.xdmf in ParaView's own readers: a deck is run through the CLI, then pvpython opens
its fields.xdmf with the Xdmf3 readers ("Xdmf3 Reader S", "Xdmf3 Reader T") and the legacy
"Xdmf Reader", and each must give one vertex cell per node, every snapshot as a time step and
the node fields as point arrays (the Xdmf3 readers draw nothing from a Polyvertex topology
without connectivity). With an impactor in the deck, impactor.xdmf must give its surface
(mesh.h5's triangles and vertices) at every snapshot, the vertices where summary.txt puts the
impactor at the end, and scripts/paraview_screenshot.py must draw both into a PNG. Skipped
(exit 77) where pvpython is not installed (Debian: paraview, python3-paraview).

usage: check_paraview.py <pdimpact> <deck> <output directory> <expected snapshots | auto>
("auto": as many as the run wrote, for a shot that stops once decided)
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

PROBE = r"""
import sys
from paraview import simple
for path in sys.argv[1:]:
    for reader in ("Xdmf3ReaderS", "Xdmf3ReaderT", "XDMFReader"):
        source = getattr(simple, reader)(
            **{"FileNames" if reader == "XDMFReader" else "FileName": [path]})
        source.UpdatePipeline(time=source.TimestepValues[-1] if source.TimestepValues else 0.0)
        info = source.GetDataInformation()
        arrays = sorted(source.PointData.keys())
        bounds = info.GetBounds()
        print(reader, info.GetNumberOfPoints(), info.GetNumberOfCells(),
              len(source.TimestepValues), ",".join(arrays), *bounds)
"""


def main():
    exe, deck, out, snapshots = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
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
        body = ((mesh["impactor_surface"].shape[0], mesh["impactor_triangles"].shape[0])
                if "impactor_surface" in mesh else None)
    written = len(glob.glob(os.path.join(out, "snapshot_*.h5")))
    expected = written if snapshots == "auto" else int(snapshots) + 1
    indices = [os.path.join(out, "fields.xdmf")]
    if body:
        indices.append(os.path.join(out, "impactor.xdmf"))
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as probe:
        probe.write(PROBE)
    done = subprocess.run(launch + [probe.name] + indices, capture_output=True, text=True,
                          timeout=300)
    os.unlink(probe.name)
    lines = [l.split() for l in done.stdout.splitlines() if l.startswith(("Xdmf", "XDMF"))]
    assert done.returncode == 0 and len(lines) == 3 * len(indices), (done.returncode, done.stdout,
                                                                     done.stderr)
    for reader, points, cells, times, arrays, *bounds in lines[:3]:
        print(f"fields.xdmf, {reader}: {points} points, {cells} cells, {times} time steps, "
              f"arrays {arrays}")
        assert int(points) == nodes and int(cells) == nodes, f"{reader}: {nodes} nodes expected"
        assert int(times) == expected, f"{reader}: {expected} time steps expected"
        assert {"damage", "displacement", "velocity"} <= set(arrays.split(",")), arrays
    checks = 3
    if body:
        with open(os.path.join(out, "summary.txt")) as f:
            summary = dict(l.split(": ", 1) for l in f.read().splitlines() if ": " in l)
        z_end = float(summary["impactor_position_m"].split()[2])  # the nose centre
        for reader, points, cells, times, arrays, *bounds in lines[3:]:
            z_min, z_max = float(bounds[4]), float(bounds[5])
            print(f"impactor.xdmf, {reader}: {points} points, {cells} triangles, {times} time "
                  f"steps, arrays {arrays}, z {z_min:.6g} to {z_max:.6g} m")
            assert (int(points), int(cells)) == body, f"{reader}: {body} expected"
            assert int(times) == expected, f"{reader}: {expected} time steps expected"
            assert "velocity" in arrays.split(","), arrays
            assert z_min - 1e-9 <= z_end <= z_max + 1e-9, f"{reader}: nose centre at z = {z_end}"
        png = os.path.join(out, "damage.png")
        script = os.path.join(os.path.dirname(__file__), "..", "..", "scripts",
                              "paraview_screenshot.py")
        drawn = subprocess.run(launch + [script, out, png, "--size", "800", "500"],
                               capture_output=True, text=True, timeout=300)
        assert drawn.returncode == 0, drawn.stderr[-2000:]
        with open(png, "rb") as f:
            head = f.read(24)
        width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
        print(f"screenshot {png}: {width} x {height} PNG")
        assert head[:8] == b"\x89PNG\r\n\x1a\n" and (width, height) == (800, 500), head
        checks += 2
    print(f"{checks} passed, 0 failed")


if __name__ == "__main__":
    main()
