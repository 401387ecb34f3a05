#include "noBoundary.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace boundaryModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(boundaryModel, none, dictionary);
}
}
