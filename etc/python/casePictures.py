# pvbatch script: ParaView pictures of a case from what foamToVTK wrote,
# the one renderer every tutorial uses (through etc/pictureFunctions).
#
# Usage: pvbatch casePictures.py CASE OUTDIR NAME [options]
#   --times T,T,...|all        write times to draw (nearest written; first and
#                              last name those; default last)
#   --colour FIELD[:COMP]      speed (|U|, default), p, rho, h, U:X, ...; solid:
#                              one colour (red), over a mesh field
#   --range LO,HI              colour range (default: over the drawn times)
#   --under CASE:FIELD         a mesh case's internal field below the particles
#                              (interFoam's alpha.water)
#   --target [T=]STL           a target surface (CASE/constant/triSurface/STL,
#                              or a path); with T=, drawn at the times nearest T
#   --lines VTK                line data drawn black (skeletons, paths)
#   --no-fluid                 only targets and lines (one picture, NAME.png)
#   --walls auto|yes|no        the boundary particles sphFoam wrote (the cloud
#                              <cloud>Walls; auto: in 2D only; yes: required)
#   --look X,Y,Z --up X,Y,Z    3D: where the camera is seen from the scene's
#                              centre (default 0.25,-1,0.35: from -y, above), up
#   --require A,B,...          fail unless the cloud has these arrays
#   --animate                  also every write time into OUTDIR/NAME/, and
#                              NAME.gif through ffmpeg when present
# Writes OUTDIR/NAME_t<T>.png per time and OUTDIR/NAME.py, which opens the
# same view in the ParaView GUI over the whole series
# (paraview --script=OUTDIR/NAME.py). Exits non-zero if ParaView reads no
# particles or required arrays are missing.
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

ap = argparse.ArgumentParser()
ap.add_argument('case')
ap.add_argument('outdir')
ap.add_argument('name')
ap.add_argument('--times', default='last')
ap.add_argument('--colour', default='speed')
ap.add_argument('--range')
ap.add_argument('--under')
ap.add_argument('--target', action='append', default=[])
ap.add_argument('--lines', action='append', default=[])
ap.add_argument('--no-fluid', action='store_true')
ap.add_argument('--walls', default='auto', choices=['auto', 'yes', 'no'])
ap.add_argument('--look', default='0.25,-1,0.35')
ap.add_argument('--up', default='0,0,1')
ap.add_argument('--require', default='U,rho')
ap.add_argument('--animate', action='store_true')
ap.add_argument('--gui', action='store_true', help=argparse.SUPPRESS)
args = ap.parse_args()
case = os.path.abspath(args.case)
os.makedirs(args.outdir, exist_ok=True)


def fail(msg):
    print(f'ParaView check failed: {msg}')
    sys.exit(1)


def vec(s):
    return [float(x) for x in s.split(',')]


def header_time(f):
    """The time foamToVTK's header comment names."""
    with open(f, errors='ignore') as fh:
        m = re.search(r"time='([^']*)'", fh.read(400))
    return float(m.group(1)) if m else 0.0


def series(files_times, path):
    """A .series file ParaView reads as one time-dependent source."""
    with open(path, 'w') as f:
        json.dump({'file-series-version': '1.0',
                   'files': [{'name': os.path.relpath(n, os.path.dirname(path)), 'time': t}
                             for n, t in sorted(files_times, key=lambda e: e[1])]}, f)
    return path


view = CreateView('RenderView')
SetActiveView(view)
if args.gui:
    try:
        AssignViewToLayout(view)   # the GUI shows a view only in a layout
    except NameError:
        pass
else:
    view.ViewSize = [1000, 750]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# The fluid: foamToVTK's cloud series (the first cloud that is not the
# control particles)
fluid = None
times = [0.0]
if not args.no_fluid:
    clouds = sorted(s for s in glob.glob(os.path.join(case, 'VTK', 'lagrangian', '*', '*.vtp.series'))
                    if not re.search(r'(Control|Walls)\.vtp\.series$', s))
    if not clouds:
        fail(f'no cloud series under {case}/VTK/lagrangian (run foamToVTK)')
    cloudName = os.path.basename(os.path.dirname(clouds[0]))
    fluid = OpenDataFile(clouds[0])
    times = list(fluid.TimestepValues) if len(fluid.TimestepValues) else [0.0]

# The drawn times: nearest written to each asked for
if args.times == 'all':
    drawn = list(times)
else:
    named = {'first': times[0], 'last': times[-1]}
    drawn = sorted({named[t] if t in named else min(times, key=lambda w: abs(w - float(t)))
                    for t in args.times.split(',')})


shown_sources = []   # what the camera frames


def at(t):
    view.ViewTime = t
    for s in GetSources().values():
        s.UpdatePipeline(t)


planar = False
spacing = 0.01
bounds = None
if fluid is not None:
    at(drawn[-1])
    info = fluid.GetDataInformation()
    n = info.GetNumberOfPoints()
    arrays = [fluid.PointData.GetArray(i).Name for i in range(len(fluid.PointData))]
    print(f'ParaView read {os.path.relpath(clouds[0], case)} at t = {drawn[-1]:g}: '
          f'{n} particles, arrays {sorted(arrays)}')
    missing = {a for a in args.require.split(',') if a} - set(arrays)
    if n == 0 or missing:
        fail(f'{n} particles, missing {sorted(missing)}')
    bounds = info.GetBounds()
    planar = bounds[5] - bounds[4] < 1e-9
    # The particle spacing from the volumes m/rho (2D: per unit depth)
    data = servermanager.Fetch(fluid)
    if data.IsA('vtkMultiBlockDataSet'):
        data = data.GetBlock(0)
    pd = data.GetPointData()
    vols = [pd.GetArray('mass').GetValue(i)/pd.GetArray('rho').GetValue(i)
            for i in range(data.GetNumberOfPoints())] if pd.GetArray('mass') else []
    if vols:
        vols.sort()
        spacing = vols[len(vols)//2]**(1/(2 if planar else 3))
    else:
        spacing = ((bounds[1] - bounds[0])*(bounds[3] - bounds[2])
                   * (1 if planar else bounds[5] - bounds[4])/n)**(1/(2 if planar else 3))

# A mesh case below (interFoam's water), its foamToVTK files as one series
lift = 0.0
if args.under:
    ucase, ufield = args.under.rsplit(':', 1)
    meshFiles = glob.glob(os.path.join(ucase, 'VTK', '*_*', 'internal.vtu'))
    if not meshFiles:
        fail(f'no foamToVTK internal.vtu under {ucase}/VTK')
    under = OpenDataFile(series([(f, header_time(f)) for f in meshFiles],
                                os.path.join(ucase, 'VTK', 'internal.vtu.series')))
    d = Show(under, view)
    shown_sources.append(under)
    ColorBy(d, ('CELLS', ufield))
    lut = GetColorTransferFunction(ufield)
    lut.ApplyPreset('Blues', True)
    lut.InvertTransferFunction()   # the preset runs dark to light: water dark
    lut.RescaleTransferFunction(0, 1)
    d.Ambient, d.Diffuse = 1.0, 0.0   # the map's own colours, unshaded
    under.UpdatePipeline(drawn[-1])
    ub = under.GetDataInformation().GetBounds()
    # Particles lie on the slab's mid-plane: lift them in front of its face
    if bounds:
        lift = ub[5] - bounds[4] + 0.01*(ub[1] - ub[0])


def show_points(source, radius, colour=None):
    """Point Gaussian splats (foamToVTK's clouds have points, no vertex
    cells), lifted in front of a mesh below; one colour, or none to be
    coloured by a field."""
    if lift:
        source = Transform(Input=source)
        source.Transform.Translate = [0, 0, lift]
    d = Show(source, view)
    shown_sources.append(source)
    d.SetRepresentationType('Point Gaussian')
    d.GaussianRadius = radius
    if planar:
        d.ShaderPreset = 'Plain circle'   # flat discs: a 2D picture needs no shading
    if colour:
        d.ColorArrayName = ['POINTS', '']
        d.AmbientColor = d.DiffuseColor = colour
    return source, d


# Boundary particles (the cloud <cloud>Walls sphFoam writes at every write
# time), grey
if fluid is not None and (args.walls == 'yes' or (args.walls == 'auto' and planar)):
    wallSeries = glob.glob(os.path.join(case, 'VTK', 'lagrangian', cloudName + 'Walls', '*.vtp.series'))
    if wallSeries:
        walls = OpenDataFile(wallSeries[0])
        walls.UpdatePipeline(times[-1])
        print(f'ParaView read {walls.GetDataInformation().GetNumberOfPoints()} boundary particles')
        show_points(walls, 0.45*spacing, [0.55, 0.55, 0.55])
    elif args.walls == 'yes':
        fail(f'no boundary particles under {case}/VTK/lagrangian/{cloudName}Walls')


# Targets: a translucent surface in 3D, its outline in the plane in 2D
targets = []
for spec in args.target:
    t, stl = spec.split('=', 1) if '=' in spec else (None, spec)
    path = stl if os.path.exists(stl) else os.path.join(case, 'constant', 'triSurface', stl)
    if not os.path.exists(path):
        fail(f'no target surface {path}')
    src = STLReader(FileNames=[path])
    if planar:
        src = Slice(Input=src)
        src.SliceType.Origin = [0, 0, bounds[4]]
        src.SliceType.Normal = [0, 0, 1]
    d = Show(src, view)
    shown_sources.append(src)
    if planar:
        d.LineWidth = 3
    else:
        d.Opacity = 0.25
    d.AmbientColor = d.DiffuseColor = [0.1, 0.5, 0.1]
    d.ColorArrayName = ['POINTS', '']
    targets.append((None if t is None else float(t), src, d, os.path.basename(stl)))

# The first line data black and bold (a skeleton's graph), the others
# (its level contours) thinner and grey
for i, f in enumerate(args.lines):
    src = LegacyVTKReader(FileNames=[f])
    d = Show(src, view)
    shown_sources.append(src)
    d.ColorArrayName = ['POINTS', '']
    d.AmbientColor = d.DiffuseColor = [0, 0, 0] if i == 0 else [0.35, 0.35, 0.35]
    d.LineWidth = 3 if i == 0 else 1.5
    d.PointSize = 6

# The fluid, coloured by the field, with the control particles (black)
field, comp = (args.colour.split(':') + [None])[:2]


def colour_by_field(fluid):
    """The particles coloured by the field, over the drawn times' range."""
    source = Calculator(Input=fluid, ResultArrayName='speed', Function='mag(U)') \
        if field == 'speed' else fluid
    _, fd = show_points(source, (0.5 if planar else 0.4)*spacing)
    ColorBy(fd, ('POINTS', field, comp) if comp else ('POINTS', field))
    lut = GetColorTransferFunction(field)
    lut.ApplyPreset('Cool to Warm', True)
    if comp:
        lut.VectorMode = 'Component'
        lut.VectorComponent = 'XYZ'.index(comp)
    if args.range:
        lo, hi = vec(args.range)
    else:
        lo, hi = float('inf'), -float('inf')
        for t in drawn:
            source.UpdatePipeline(t)
            arr = source.PointData[field]
            a = arr.GetRange('XYZ'.index(comp) if comp else (0 if arr.GetNumberOfComponents() == 1 else -1))
            lo, hi = min(lo, a[0]), max(hi, a[1])
        if hi <= lo:   # a uniform field: mid-map, its value at the bar's centre
            lo, hi = lo - max(abs(lo), 1e-30)*1e-3, hi + max(abs(hi), 1e-30)*1e-3
    lut.RescaleTransferFunction(lo, hi)
    fd.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = {'speed': '|U| [m/s]', 'p': 'p [Pa]', 'rho': 'rho [kg/m^3]', 'h': 'h [m]'}.get(
        field, field + (f' {comp}' if comp else ''))
    bar.ComponentTitle = ''
    bar.TitleColor = bar.LabelColor = [0, 0, 0]


if fluid is not None:
    if field == 'solid':
        show_points(fluid, 0.5*spacing, [0.9, 0.2, 0.1])
    else:
        colour_by_field(fluid)
    controls = glob.glob(os.path.join(case, 'VTK', 'lagrangian', cloudName + 'Control', '*.vtp.series'))
    if controls:
        control = OpenDataFile(controls[0])
        show_points(control, 0.25*spacing, [0, 0, 0])

label = Text(Text='')
ld = Show(label, view)
ld.FontSize = 14
ld.Color = [0, 0, 0]

def frame(ts):
    """The camera on everything shown at any of the times ts, so that the
    pictures of one run at several times (and an animation's frames) share
    a frame: in 2D straight down the empty direction, in 3D from --look."""
    b = [float('inf'), -float('inf')]*3
    for t in ts:
        for src in shown_sources:
            src.UpdatePipeline(t)
            sb = src.GetDataInformation().GetBounds()
            if sb[0] <= sb[1]:
                b = [min(b[k], sb[k]) if k % 2 == 0 else max(b[k], sb[k]) for k in range(6)]
    if b[0] > b[1]:
        return
    flat = planar or b[5] - b[4] < 1e-9
    look = [0, 0, 1] if flat else vec(args.look)
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraPosition = look
    view.CameraViewUp = [0, 1, 0] if flat else vec(args.up)
    view.ResetCamera(*b)


def draw(t, png):
    """One picture at time t: the targets of the nearest key time."""
    timed = [tg for tg in targets if tg[0] is not None]
    nearest = min((tg[0] for tg in timed), key=lambda k: abs(k - t)) if timed else None
    for tt, src, d, name in targets:
        d.Visibility = int(tt is None or tt == nearest)
    shown = [name for tt, src, d, name in targets if tt is None or tt == nearest]
    label.Text = '   '.join(x for x in (
        args.name if args.no_fluid else os.path.basename(case.rstrip('/')),
        f't = {t:g} s' if fluid is not None else '',
        ('target ' + ', '.join(os.path.splitext(s)[0] for s in shown)) if shown else '') if x)
    at(t)
    Render(view)
    if png:
        SaveScreenshot(png, view)
        print(f'rendered {png}')


if args.gui:
    # The same view in the GUI, at the last drawn time, the series animatable
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = drawn[-1]
    frame(times)
    draw(drawn[-1], None)
else:
    frame(drawn)
    if args.no_fluid:
        draw(0.0, os.path.join(args.outdir, f'{args.name}.png'))
    else:
        for t in drawn:
            draw(t, os.path.join(args.outdir, f'{args.name}_t{t:g}.png'))
    if args.animate and fluid is not None:
        frames = os.path.join(args.outdir, args.name)
        shutil.rmtree(frames, ignore_errors=True)
        os.makedirs(frames)
        frame(times)
        for i, t in enumerate(times):
            draw(t, os.path.join(frames, f'frame_{i:04d}.png'))
        print(f'animation: {len(times)} frames in {frames}')
        if shutil.which('ffmpeg'):
            gif = os.path.join(args.outdir, f'{args.name}.gif')
            subprocess.run(['ffmpeg', '-y', '-loglevel', 'error', '-framerate', '10',
                            '-i', os.path.join(frames, 'frame_%04d.png'),
                            '-vf', 'scale=600:-1', gif], check=True)
            print(f'animation: {gif}')
    # The script a user opens for the same view: this one, in the GUI
    argv = [a for a in sys.argv[1:] if a != '--animate']
    argv[0:2] = [case, os.path.abspath(args.outdir)]
    argv = [os.path.abspath(a) if os.path.exists(a) and not os.path.isabs(a) else a for a in argv]
    if args.under:   # CASE:FIELD, its case from wherever the GUI starts
        k = argv.index(args.under)
        argv[k] = f'{os.path.abspath(ucase)}:{ufield}'
    with open(os.path.join(args.outdir, f'{args.name}.py'), 'w') as f:
        f.write(f'''# The view of {args.name}_t*.png in the ParaView GUI, the series animatable:
#   paraview --script={os.path.abspath(os.path.join(args.outdir, args.name + '.py'))}
import sys
sys.argv = [{os.path.abspath(sys.argv[0])!r}] + {argv + ['--gui']!r}
exec(open(sys.argv[0]).read())
''')
