#include "contour.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace smoothingLengthModels
{
    defineTypeNameAndDebug(contour, 0);
    addToRunTimeSelectionTable(smoothingLengthModel, contour, dictionary);
}
}
