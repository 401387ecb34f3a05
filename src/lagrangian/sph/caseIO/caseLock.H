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
    Foam::caseLock

Description
    One run per case: <case>/.sphFoam.lock, holding "pid <pid> host <host>",
    taken at start-up with an exclusive flock(2) held for the run's life.
    A second run in the case is refused with a FatalError naming the
    process that holds it. The kernel drops the flock when its process
    dies, so a lock file left by a killed run is stale: it is taken over
    with a warning naming the dead process. A lock file from another host
    is refused (its flock may not reach here): remove it if no run is
    there. Removed at the end of the run, a serial FatalError's exit
    included; a parallel FatalError ends by MPI_Abort, which skips it: the
    file stays, stale, for the next run to take over.

    In parallel the master takes it in the global case folder and every
    processor stops if it is refused.

SourceFiles
    caseLock.C

\*---------------------------------------------------------------------------*/

#ifndef caseLock_H
#define caseLock_H

#include "fileName.H"
#include "string.H"

namespace Foam
{

class caseLock
{
    //- The lock file
    const fileName file_;

    //- Its descriptor while held (-1: not held)
    int fd_;

    //- Try to take it: empty, or why it is refused
    string take();

public:

    //- The lock file's name in the case folder
    static const word lockName;

    //- Take the lock of the case at casePath (the global case in parallel)
    explicit caseLock(const fileName& casePath);

    caseLock(const caseLock&) = delete;
    void operator=(const caseLock&) = delete;

    ~caseLock();

    //- Remove the lock file if it is still this run's and let it go
    void release();
};

} // End namespace Foam

#endif
