#include "fixed.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace smoothingLengthModels
{
    defineTypeNameAndDebug(fixed, 0);
    addToRunTimeSelectionTable(smoothingLengthModel, fixed, dictionary);
}
}


Foam::smoothingLengthModels::fixed::fixed(const dictionary& dict)
:
    smoothingLengthModel(dict),
    h_(dict.getOrDefault<scalar>("h", 0))
{
    if (dict.found("h") && !(h_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "h must be positive (or absent: the seeded h), not " << h_
            << exit(FatalIOError);
    }
}


void Foam::smoothingLengthModels::fixed::initialise(sphFluidState& s)
{
    if (h_ > 0) s.h = h_;
}
