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
    Foam::stopSignal

Description
    SIGTERM and SIGINT stop the run cleanly: the handler only sets a flag
    (nothing else is safe in a handler), the time loop asks requested()
    after each step and then writes that time (as stopAt writeNow does)
    and ends with exit status 0. In parallel the flag is reduced, so a
    signal to any processor stops every one at the same time. The handler
    is one-shot (SA_RESETHAND): a second signal kills as usual, and the
    staged writes keep the case complete even then. Imitates OpenFOAM's
    sigStopAtWriteNow, which cannot be used here: it is enabled by an
    optimisation switch and writes through Time, not through safeTimeWrite.

SourceFiles
    stopSignal.C

\*---------------------------------------------------------------------------*/

#ifndef stopSignal_H
#define stopSignal_H

#include <csignal>

namespace Foam
{

class stopSignal
{
    struct sigaction oldTerm_;
    struct sigaction oldInt_;

    //- The signal caught on any processor (0: none), as last reduced
    int signal_;

public:

    //- Catch SIGTERM and SIGINT
    stopSignal();

    stopSignal(const stopSignal&) = delete;
    void operator=(const stopSignal&) = delete;

    //- The handlers in place before
    ~stopSignal();

    //- A stop was asked for, on any processor (collective in parallel)
    bool requested();

    //- The signal that asked for it ("SIGTERM", "SIGINT")
    const char* name() const;
};

} // End namespace Foam

#endif
