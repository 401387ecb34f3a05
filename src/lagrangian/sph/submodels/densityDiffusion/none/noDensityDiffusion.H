/*---------------------------------------------------------------------------*\
Class
    Foam::densityDiffusionModels::none

Description
    No density diffusion (the default): inactive, costs nothing.

SourceFiles
    noDensityDiffusion.C

\*---------------------------------------------------------------------------*/

#ifndef densityDiffusionModels_none_H
#define densityDiffusionModels_none_H

#include "densityDiffusionModel.H"

namespace Foam
{
namespace densityDiffusionModels
{

class none
:
    public densityDiffusionModel
{
public:

    TypeName("none");

    none(const dictionary& dict, const dictionary& eosDict)
    :
        densityDiffusionModel(dict, eosDict)
    {}

    virtual bool active() const { return false; }

    virtual void addRate
    (
        const sphFluidState& s,
        const vector& g,
        scalarField& drhodt
    ) const
    {}
};

} // End namespace densityDiffusionModels
} // End namespace Foam

#endif
