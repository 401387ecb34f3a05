/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Description
    The write of a step, staged and checked (safeTimeWrite): the time
    directory appears complete or not at all, and a failed write stops the
    run. After SIGTERM or SIGINT this step is written and the run ends.

\*---------------------------------------------------------------------------*/

// SIGTERM/SIGINT: this step is done; write it and end (the same
// step on every processor)
const bool stopNow = stop.requested();
if (stopNow)
{
    Info<< nl << stop.name() << " caught: writing time "
        << runTime.timeName() << " and stopping" << nl;
    runTime.stopAt(Time::stopAtControls::saWriteNow);
    runTime.setEndTime(runTime.value());
}

// Staged and checked: the time directory appears complete or not
// at all, and a failed write stops the run
safeTimeWrite staged(runTime, stopNow);
if (staged.active())
{
    staged.commit
    (
        staged.run
        ([&]{ return stopNow ? runTime.writeNow() : runTime.write(); })
    );
}
