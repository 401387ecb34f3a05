#include "linear.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(equationOfState, linear, dictionary);
}
}


Foam::equationsOfState::linear::linear(const dictionary& dict)
:
    equationOfState(dict),
    k_(readK(dict))
{}


Foam::scalar Foam::equationsOfState::linear::readK(const dictionary& dict)
{
    const scalar k =
        dict.found("k") ? dict.get<scalar>("k") : sqr(dict.get<scalar>("c0"));
    if (k <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "stiffness k (or c0) must be positive" << exit(FatalIOError);
    }
    return k;
}
