/*---------------------------------------------------------------------------*\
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
