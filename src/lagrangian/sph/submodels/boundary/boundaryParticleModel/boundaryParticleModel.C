#include "boundaryParticleModel.H"

Foam::boundaryParticleModel::boundaryParticleModel
(
    const dictionary& dict,
    const polyMesh& mesh
)
:
    boundaryModel(dict, mesh),
    mesh_(mesh),
    spacing_(dict.getOrDefault<scalar>("spacing", 0))
{
    if (spacing_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "spacing must be positive (or absent), not " << spacing_
            << exit(FatalIOError);
    }
}


void Foam::boundaryParticleModel::setParticles
(
    sphFluidState& s,
    const pointField& xb
)
{
    const scalar h = max(s.h);
    grid_.reset(mesh_.bounds(), s.listKappa*h, mesh_.solutionD());
    s.xb = pointField(xb, grid_.sort(xb));
    s.hb.setSize(s.xb.size(), h);
}


void Foam::boundaryParticleModel::findNeighbours(sphFluidState& s) const
{
    // Particles behind the walls fall in the grid's edge cells (the grid
    // box is the mesh), which the fluid next to the wall still scans
    grid_.neighbours(s.x, s.h, s.xb, s.hb, s.listKappa, false, s.wallNbr);
}
