#include "artificial.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(artificial, 0);
    addToRunTimeSelectionTable(viscosityModel, artificial, dictionary);
}
}


Foam::viscosityModels::artificial::artificial(const dictionary& dict)
:
    viscosityModel(dict),
    alpha_(dict.get<scalar>("alpha")),
    beta_(dict.getOrDefault<scalar>("beta", 0))
{
    if (alpha_ < 0 || beta_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "alpha and beta must be >= 0" << exit(FatalIOError);
    }
}


void Foam::viscosityModels::artificial::addCoeffs(viscousCoeffs& coeffs) const
{
    coeffs.alpha += alpha_;
    coeffs.beta += beta_;
}


// ************************************************************************* //
