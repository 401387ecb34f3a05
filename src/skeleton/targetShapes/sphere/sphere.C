#include "sphere.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace targetShapes
{
    defineTypeNameAndDebug(sphere, 0);
    addToRunTimeSelectionTable(targetShape, sphere, dictionary);
}
}


Foam::targetShapes::sphere::sphere(const dictionary& dict)
:
    centre_(dict.get<point>("centre")),
    radius_(dict.getCheck<scalar>("radius", [](scalar r) { return r > 0; }))
{}


// ************************************************************************* //
