#include "laminar.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(laminar, 0);
    addToRunTimeSelectionTable(viscosityModel, laminar, dictionary);
}
}


Foam::viscosityModels::laminar::laminar(const dictionary& dict)
:
    viscosityModel(dict),
    nu_(dict.get<scalar>("nu"))
{
    if (nu_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "nu must be >= 0, not " << nu_ << exit(FatalIOError);
    }
}


void Foam::viscosityModels::laminar::addCoeffs(viscousCoeffs& coeffs) const
{
    coeffs.nu += nu_;
}


// ************************************************************************* //
