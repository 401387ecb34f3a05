# pvbatch script: the fluid of key-frame runs over each frame's target,
# rendered by ParaView from what foamToVTK wrote (runs/<run>/VTK).
# Usage: pvbatch keyFramePictures.py RUNS OUTDIR RUN[,RUN...] TIME=STL...
#   e.g. pvbatch keyFramePictures.py runs pictures force-s1,none 1=tree.stl 2=torus.stl
# For each run and frame: OUTDIR/<run>_t<time>.png, the particles at the
# written time nearest the frame's (coloured by speed) with the control
# particles (black), over the target (RUNS/shapes/constant/triSurface/STL):
# a translucent surface in 3D, its outline in the run's plane in 2D. Also
# OUTDIR/view.py, which opens the last of them in the ParaView GUI
# (paraview --script=view.py). Exits non-zero if ParaView reads no
# particles or the fields are missing.
import json
import os
import sys
from paraview.simple import *  # noqa: F401,F403

runs_dir, out_dir, run_list = sys.argv[1:4]
frames = [(float(a.split('=')[0]), a.split('=')[1]) for a in sys.argv[4:]]
os.makedirs(out_dir, exist_ok=True)


def at_time(series, t):
    """(file, time) of a foamToVTK .series file's entry nearest t."""
    with open(series) as f:
        files = json.load(f)['files']
    best = min(files, key=lambda e: abs(e['time'] - t))
    return os.path.join(os.path.dirname(series), best['name']), best['time']


def render(run, t, stl):
    vtk = os.path.join(runs_dir, run, 'VTK', 'lagrangian')
    fluid_file, tw = at_time(os.path.join(vtk, 'sph', 'sph.vtp.series'), t)
    fluid = XMLPolyDataReader(FileName=[fluid_file])
    fluid.UpdatePipeline()
    arrays = [fluid.PointData.GetArray(i).Name for i in range(len(fluid.PointData))]
    n = fluid.GetDataInformation().GetNumberOfPoints()
    if n == 0 or not {'U', 'rho'} <= set(arrays):
        print(f'ParaView check failed: {fluid_file}: {n} particles, arrays {arrays}')
        sys.exit(1)
    bounds = fluid.GetDataInformation().GetBounds()
    planar = bounds[5] - bounds[4] < 1e-9

    view = CreateView('RenderView')
    view.ViewSize = [1000, 800]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    target = STLReader(FileNames=[os.path.join(runs_dir, 'shapes', 'constant', 'triSurface', stl)])
    if planar:
        outline = Slice(Input=target)
        outline.SliceType.Origin = [0, 0, bounds[4]]
        outline.SliceType.Normal = [0, 0, 1]
        d = Show(outline, view)
        d.LineWidth = 3
    else:
        d = Show(target, view)
        d.Opacity = 0.25
    d.AmbientColor = d.DiffuseColor = [0.1, 0.5, 0.1]
    d.ColorArrayName = ['POINTS', '']

    speed = Calculator(Input=fluid, ResultArrayName='speed', Function='mag(U)')
    d = Show(speed, view)
    d.SetRepresentationType('Point Gaussian')
    spacing = ((bounds[1] - bounds[0])*(bounds[3] - bounds[2])*(1 if planar else bounds[5] - bounds[4])
               / n)**(1/(2 if planar else 3))
    d.GaussianRadius = 0.4*spacing
    ColorBy(d, ('POINTS', 'speed'))
    lut = GetColorTransferFunction('speed')
    lut.ApplyPreset('Cool to Warm', True)
    d.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = '|U| [m/s]'
    bar.ComponentTitle = ''
    bar.TitleColor = bar.LabelColor = [0, 0, 0]

    control_series = os.path.join(vtk, 'sphControl', 'sphControl.vtp.series')
    if os.path.exists(control_series):
        control = XMLPolyDataReader(FileName=[at_time(control_series, t)[0]])
        c = Show(control, view)
        c.SetRepresentationType('Point Gaussian')
        c.GaussianRadius = 0.15*spacing
        c.ColorArrayName = ['POINTS', '']
        c.AmbientColor = c.DiffuseColor = [0, 0, 0]

    text = Text(Text=f'{run}   t = {tw:g} s   target {os.path.splitext(stl)[0]}')
    td = Show(text, view)
    td.FontSize = 14
    td.Color = [0, 0, 0]
    target.UpdatePipeline()
    tb = target.GetDataInformation().GetBounds()
    centre = [0.5*(tb[0] + tb[1]), 0.5*(tb[2] + tb[3]), 0.5*(tb[4] + tb[5])]
    # 2D: straight down the empty direction; 3D: the frames lie in the
    # x-z plane, so along y, a little from the side and above
    look = [0, 0, 1] if planar else [0.25, -1, 0.35]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[k] + look[k] for k in range(3)]
    view.CameraViewUp = [0, 1, 0] if planar else [0, 0, 1]
    view.ResetCamera()
    png = os.path.join(out_dir, f'{run}_t{t:g}.png')
    Render(view)
    SaveScreenshot(png, view)
    print(f'rendered {png} ({n} particles at t = {tw:g} s)')
    Delete(view)
    return fluid_file, stl


last = None
for run in run_list.split(','):
    for t, stl in frames:
        last = render(run, t, stl)

# A script a user opens in the GUI for the same view, interactively
with open(os.path.join(out_dir, 'view.py'), 'w') as f:
    f.write(f'''# paraview --script={os.path.join(out_dir, 'view.py')}
from paraview.simple import *
target = STLReader(FileNames=[{os.path.abspath(os.path.join(runs_dir, 'shapes', 'constant', 'triSurface', last[1]))!r}])
Show(target).Opacity = 0.25
fluid = XMLPolyDataReader(FileName=[{os.path.abspath(last[0])!r}])
d = Show(fluid)
d.SetRepresentationType('Point Gaussian')
ColorBy(d, ('POINTS', 'U', 'Magnitude'))
Render()
''')
