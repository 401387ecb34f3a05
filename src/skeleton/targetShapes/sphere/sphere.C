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
    radius_(dict.get<scalar>("radius"))
{
    if (radius_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "radius must be > 0, not " << radius_ << exit(FatalIOError);
    }
}


// ************************************************************************* //
