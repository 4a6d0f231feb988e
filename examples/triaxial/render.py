"""Renders a triaxial test's last state with ParaView (pvbatch):

  pvbatch render.py tri_full_100.out/states.xdmf specimen_100.png

The spheres (glyphs of their radii, coloured by their speed) and the
membrane cut open on the side facing the camera, the platens in grey. Without a display, run it
under xvfb-run (Debian's paraview is built for X).
"""
import sys

from paraview.simple import (Clip, ColorBy, CreateRenderView, GetColorTransferFunction, Glyph, Render,
                             SaveScreenshot, Show, Threshold, XDMFReader)

path, png = sys.argv[1], sys.argv[2]
data = XDMFReader(FileNames=[path])  # the XDMF 2 reader keeps the spheres and shells apart
data.UpdatePipelineInformation()
t_end = data.TimestepValues[-1] if data.TimestepValues else 0.0

view = CreateRenderView()
view.ViewSize = [900, 1200]
view.ViewTime = t_end
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
view.OrientationAxesVisibility = 0

# The spheres are the points with a radius; the shells the cells with a part.
spheres = Threshold(Input=data, Scalars=["POINTS", "radius"], LowerThreshold=0.0, UpperThreshold=1e9)
glyphs = Glyph(Input=spheres, GlyphType="Sphere")
glyphs.ScaleArray = ["POINTS", "radius"]
glyphs.ScaleFactor = 2.0  # the glyph is a sphere of diameter 1
glyphs.GlyphMode = "All Points"
glyphs.GlyphType.ThetaResolution = 12
glyphs.GlyphType.PhiResolution = 12
shown = Show(glyphs, view)
ColorBy(shown, ("POINTS", "velocity", "Magnitude"))
lut = GetColorTransferFunction("velocity")
lut.ApplyPreset("Viridis (matplotlib)", True)
shown.SetScalarBarVisibility(view, False)

# The membrane (part 12) cut open on the camera's side; the platens whole.
membrane = Threshold(Input=data, Scalars=["CELLS", "part"], LowerThreshold=12, UpperThreshold=12)
cut = Clip(Input=membrane, ClipType="Plane")
cut.ClipType.Origin = [0.0, 0.0, 0.0]
cut.ClipType.Normal = [0.0, -1.0, 0.0]
m = Show(cut, view)
m.DiffuseColor = [0.85, 0.55, 0.35]
m.Opacity = 0.8
m.ColorArrayName = ["POINTS", ""]
platens = Threshold(Input=data, Scalars=["CELLS", "part"], LowerThreshold=10, UpperThreshold=11)
p = Show(platens, view)
p.DiffuseColor = [0.6, 0.6, 0.6]
p.ColorArrayName = ["POINTS", ""]

view.CameraPosition = [0.0, -1.0, 0.35]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera()
view.GetActiveCamera().Dolly(1.4)  # the specimen fills the frame
Render(view)
SaveScreenshot(png, view, ImageResolution=[900, 1200])
print(f"{png}: the state at t = {t_end:g} s")
