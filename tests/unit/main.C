/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Application
    sphUnitTests

Description
    GoogleTest unit tests of libsphLagrangian. Fatal errors are turned into
    exceptions (Foam::error / Foam::IOerror) so that tests can catch them.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>
#include "error.H"

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();
    return RUN_ALL_TESTS();
}
