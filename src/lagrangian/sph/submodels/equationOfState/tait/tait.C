#include "tait.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(tait, 0);
    addToRunTimeSelectionTable(equationOfState, tait, dictionary);
}
}


Foam::equationsOfState::tait::tait(const dictionary& dict)
:
    equationOfState(dict),
    c0_(dict.get<scalar>("c0")),
    gamma_(dict.getOrDefault<scalar>("gamma", 7)),
    B_(rho0_*c0_*c0_/gamma_)
{
    if (c0_ <= 0 || gamma_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "c0 must be positive and gamma >= 1" << exit(FatalIOError);
    }
}
