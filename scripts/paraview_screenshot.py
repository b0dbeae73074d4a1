#!/usr/bin/env pvpython
"""A picture of a pdimpact run in ParaView: the nodes at their deformed positions coloured by a
field (damage by default), the impactor's surface beside them, at one snapshot.

usage: xvfb-run -a pvpython --force-offscreen-rendering scripts/paraview_screenshot.py \\
           RUN_DIR OUT.png [--field damage] [--time SECONDS] [--cut-y 0]

RUN_DIR is a run's output directory (fields.xdmf, and impactor.xdmf where the deck has an
impactor). --time picks the snapshot nearest to it (default: the last). --cut-y keeps the nodes
with y >= that value [m], so a section through the impact shows the inside. Written for
ParaView 5.11 (Debian bookworm: paraview, python3-paraview).
"""
import argparse
import os

from paraview import simple


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_dir")
    parser.add_argument("png")
    parser.add_argument("--field", default="damage")
    parser.add_argument("--time", type=float, default=None)
    parser.add_argument("--cut-y", type=float, default=None)
    parser.add_argument("--size", type=int, nargs=2, default=[1400, 900])
    args = parser.parse_args()

    nodes = simple.Xdmf3ReaderS(FileName=[os.path.join(args.run_dir, "fields.xdmf")])
    times = list(nodes.TimestepValues) or [0.0]
    time = times[-1] if args.time is None else min(times, key=lambda t: abs(t - args.time))
    nodes.UpdatePipeline(time=time)
    if args.field not in nodes.PointData.keys():
        raise SystemExit(f"{args.run_dir}: no field '{args.field}' (has: "
                         f"{', '.join(nodes.PointData.keys())})")
    shown = simple.WarpByVector(Input=nodes, Vectors=["POINTS", "displacement"])
    if args.cut_y is not None:
        shown = simple.Clip(Input=shown, ClipType="Plane", Crinkleclip=1)
        shown.ClipType.Origin = [0, args.cut_y, 0]
        shown.ClipType.Normal = [0, -1, 0]

    view = simple.CreateView("RenderView")
    view.ViewSize = args.size
    view.ViewTime = time
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    display = simple.Show(shown, view)
    display.SetRepresentationType("Points")
    display.PointSize = 6
    display.RenderPointsAsSpheres = 1
    simple.ColorBy(display, ("POINTS", args.field))
    lut = simple.GetColorTransferFunction(args.field)
    lut.ApplyPreset("Rainbow Uniform", True)
    lut.RescaleTransferFunction(0.0, 1.0)
    bar = simple.GetScalarBar(lut, view)
    bar.Title = args.field
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    display.SetScalarBarVisibility(view, True)

    impactor_path = os.path.join(args.run_dir, "impactor.xdmf")
    if os.path.exists(impactor_path):
        impactor = simple.Xdmf3ReaderS(FileName=[impactor_path])
        body = simple.Show(impactor, view)
        body.SetRepresentationType("Surface")
        body.ColorArrayName = ["POINTS", ""]
        body.AmbientColor = body.DiffuseColor = [0.55, 0.55, 0.6]
        body.Specular = 0.3

    title = simple.Text(Text=f"{os.path.basename(os.path.normpath(args.run_dir))}: "
                             f"{args.field} at t = {time * 1e3:.3f} ms")
    label = simple.Show(title, view)
    label.Color = [0, 0, 0]
    label.FontSize = 14
    label.WindowLocation = "Upper Center"

    view.ResetCamera()
    camera = view.GetActiveCamera()
    camera.Elevation(-60)
    camera.Azimuth(25)
    view.ResetCamera()
    camera.Dolly(1.3)
    simple.Render(view)
    simple.SaveScreenshot(args.png, view, ImageResolution=args.size)
    print(f"wrote {args.png} ({args.field} at t = {time:.6g} s)")


if __name__ == "__main__":
    main()
