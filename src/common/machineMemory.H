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
    Foam::machineMemory

Description
    The memory this machine can still give (MemAvailable in /proc/meminfo),
    and a check that refuses work which would not fit, with the figures,
    before anything is allocated: a typo in a spacing or a kernel length
    should be an error message, not the kernel's out-of-memory killer.

\*---------------------------------------------------------------------------*/

#ifndef machineMemory_H
#define machineMemory_H

#include "dictionary.H"
#include "error.H"
#include <fstream>
#include <algorithm>
#include <sys/resource.h>
#include <string>

namespace Foam
{

class machineMemory
{
public:

    //- What sphFoam holds per particle, fluid or boundary (measured in 3D:
    //  845 MB for 343k particles); sphInit refuses what sphFoam could not
    //  run
    static constexpr double bytesPerParticle = 2500;

    //- Bytes available (0 if unknown: no check): MemAvailable, or less
    //  when the process's address space is limited (ulimit -v)
    static double available()
    {
        double limit = 0;
        rlimit rl;
        if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
        {
            limit = rl.rlim_cur;
        }
        const double mem = memAvailable();
        if (limit > 0) return mem > 0 ? std::min(mem, limit) : limit;
        return mem;
    }

    static double memAvailable()
    {
        std::ifstream is("/proc/meminfo");
        std::string key;
        double kB;
        std::string unit;
        while (is >> key >> kB >> unit)
        {
            if (key == "MemAvailable:") return kB*1024;
        }
        return 0;
    }

    //- FatalIOError in dict when count items of bytesEach exceed what is
    //  available; what says what they are, why what caused them
    static void check
    (
        const dictionary& dict,
        const double count,
        const double bytesEach,
        const std::string& what,
        const std::string& why
    )
    {
        const double need = count*bytesEach, have = available();
        if (have > 0 && need > have)
        {
            FatalIOErrorInFunction(dict)
                << "about " << count << " " << what.c_str() << " would need "
                << need/1073741824.0 << " GiB, above the "
                << have/1073741824.0 << " GiB this machine has available: "
                << why.c_str() << exit(FatalIOError);
        }
    }
};

} // End namespace Foam

#endif
