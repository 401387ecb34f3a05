#include "deltaSPH.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace densityDiffusionModels
{
    defineTemplateTypeNameAndDebugWithName(molteni, "molteni", 0);
    defineTemplateTypeNameAndDebugWithName(antuono, "antuono", 0);
    defineTemplateTypeNameAndDebugWithName(fourtakas, "fourtakas", 0);
    addToRunTimeSelectionTable(densityDiffusionModel, molteni, dictionary);
    addToRunTimeSelectionTable(densityDiffusionModel, antuono, dictionary);
    addToRunTimeSelectionTable(densityDiffusionModel, fourtakas, dictionary);
}
}
