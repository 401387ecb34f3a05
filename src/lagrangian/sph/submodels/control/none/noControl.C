#include "noControl.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace controlModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(controlModel, none, dictionary);
}
}
