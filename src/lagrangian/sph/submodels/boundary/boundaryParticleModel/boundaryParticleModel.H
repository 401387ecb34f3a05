/*---------------------------------------------------------------------------*\
Class
    Foam::boundaryParticleModel

Description
    The part every boundary model with boundary particles shares: the
    `spacing` keyword (default: the fluid spacing), placing the particles
    (sorted on their own grid, h = the fluid's largest), a memory estimate
    before they are sampled, and finding the
    fluid's wall neighbours. akinci2012 and adami2012 differ only in where
    the particles go and how they push.

SourceFiles
    boundaryParticleModel.C

\*---------------------------------------------------------------------------*/

#ifndef boundaryParticleModel_H
#define boundaryParticleModel_H

#include "boundaryModel.H"
#include "cellGrid.H"

namespace Foam
{

class boundaryParticleModel
:
    public boundaryModel
{
protected:

    const polyMesh& mesh_;
    const dictionary dict_;
    const scalar spacing_;
    cellGrid grid_;

    //- The boundary spacing: the dictionary's or the fluid's
    scalar spacing(const scalar fluidSpacing) const
    {
        return spacing_ > 0 ? spacing_ : fluidSpacing;
    }

    //- Refuse (FatalIOError) before sampling when particles at spacing dx
    //  filling layers `thickness` thick on each side of the walls (0: one
    //  layer) would not fit in the machine's available memory
    void checkMemory(const scalar dx, const scalar thickness, const label nDim) const;

    //- Store xb in s, sorted by grid cell, with h = max fluid h
    void setParticles(sphFluidState& s, const pointField& xb);

public:

    boundaryParticleModel(const dictionary& dict, const polyMesh& mesh);

    virtual void findNeighbours(sphFluidState& s) const;
};

} // End namespace Foam

#endif
