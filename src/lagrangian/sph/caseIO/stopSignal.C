/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

#include "stopSignal.H"
#include "Pstream.H"
#include "error.H"

namespace
{

volatile std::sig_atomic_t caught = 0;

extern "C" void catchStop(int sig)
{
    caught = sig;
}

void install(const int sig, struct sigaction& old)
{
    struct sigaction action;
    action.sa_handler = catchStop;
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigemptyset(&action.sa_mask);
    if (sigaction(sig, &action, &old) != 0)
    {
        FatalErrorInFunction
            << "cannot catch signal " << sig << Foam::exit(Foam::FatalError);
    }
}

} // End anonymous namespace


Foam::stopSignal::stopSignal()
:
    signal_(0)
{
    install(SIGTERM, oldTerm_);
    install(SIGINT, oldInt_);
}


Foam::stopSignal::~stopSignal()
{
    sigaction(SIGTERM, &oldTerm_, nullptr);
    sigaction(SIGINT, &oldInt_, nullptr);
}


bool Foam::stopSignal::requested()
{
    signal_ = caught;
    if (Pstream::parRun()) reduce(signal_, maxOp<int>());
    return signal_ != 0;
}


const char* Foam::stopSignal::name() const
{
    return signal_ == SIGTERM ? "SIGTERM" : signal_ == SIGINT ? "SIGINT" : "a signal";
}
