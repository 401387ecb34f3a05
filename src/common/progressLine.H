/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Class
    Foam::progressLine

Description
    The run's progress with an ETA, printed at write times and every ~10 s
    of wall time: "Progress 42 %  step 1200  elapsed 31 s  ETA 43 s".
    Durations are formatted from a scalar (s, min, h, days), so an end time
    of 1e9 s gives a long ETA, not a label overflow and a SIGFPE.
    stopAt nextWrite/writeNow leave no end time to measure against.

\*---------------------------------------------------------------------------*/

#ifndef progressLine_H
#define progressLine_H

#include "Time.H"
#include "clockValue.H"
#include <sstream>
#include <iomanip>
#include <string>

namespace Foam
{

class progressLine
{
    const Time& runTime_;
    const clockValue wallStart_;
    const scalar tStart_;
    scalar lastReport_;

public:

    //- A duration in seconds as people read it: "42 s", "12 min", "3.5 h",
    //  "1.2e+04 days"
    static std::string duration(const scalar seconds)
    {
        std::ostringstream os;
        if (!(seconds < 1e300)) { os << "unknown"; }
        else if (seconds < 120) { os << std::fixed << std::setprecision(0) << seconds << " s"; }
        else if (seconds < 7200) { os << std::fixed << std::setprecision(0) << seconds/60 << " min"; }
        else if (seconds < 172800) { os << std::fixed << std::setprecision(1) << seconds/3600 << " h"; }
        else { os << std::setprecision(3) << seconds/86400 << " days"; }
        return os.str();
    }

    explicit progressLine(const Time& runTime)
    :
        runTime_(runTime),
        wallStart_(true),
        tStart_(runTime.value()),
        lastReport_(0)
    {}

    //- Wall seconds since the time loop began
    scalar elapsed() const { return wallStart_.elapsed(); }

    //- Print the line if this is a write time or 10 s have passed
    void update(const label step)
    {
        const scalar wall = wallStart_.elapsed();
        if (!runTime_.writeTime() && wall - lastReport_ <= 10) return;
        lastReport_ = wall;

        const scalar span = runTime_.endTime().value() - tStart_;
        Info<< "Progress ";
        if (span > 0 && span < 0.5*VGREAT)
        {
            const scalar done =
                min(max((runTime_.value() - tStart_)/span, scalar(0)), scalar(1));
            Info<< label(100*done) << " %  step " << step << "  elapsed "
                << duration(wall).c_str() << "  ETA "
                << (done > 0 ? duration(wall*(1 - done)/done) : "unknown").c_str()
                << nl;
        }
        else
        {
            Info<< "step " << step << "  elapsed " << duration(wall).c_str()
                << "  (stopping at the next write)" << nl;
        }
    }
};

} // End namespace Foam

#endif
