#include "boundaryModel.H"
#include "selectModel.H"

namespace Foam
{
    defineTypeNameAndDebug(boundaryModel, 0);
    defineRunTimeSelectionTable(boundaryModel, dictionary);
}


Foam::autoPtr<Foam::boundaryModel> Foam::boundaryModel::New
(
    const dictionary& dict,
    const polyMesh& mesh
)
{
    return selectModel<boundaryModel>(dict, "boundary", mesh);
}


void Foam::boundaryModel::addDensity
(
    const sphFluidState& s,
    const sphKernelTable& W,
    scalarField& rho
) const
{
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        for (label k = s.wallNbr.begin(i); k < s.wallNbr.end(i); ++k)
        {
            const label b = s.wallNbr[k];
            sum += s.mb[b]*W.W(mag(s.x[i] - s.xb[b]), 0.5*(s.h[i] + s.hb[b]));
        }
        rho[i] += sum;
    }
}


void Foam::boundaryModel::addDensityRate
(
    const sphFluidState& s,
    const sphKernelTable& W,
    scalarField& drhodt
) const
{
    const label n = s.size();
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar sum = 0;
        for (label k = s.wallNbr.begin(i); k < s.wallNbr.end(i); ++k)
        {
            const label b = s.wallNbr[k];
            const vector rib = s.x[i] - s.xb[b];
            const scalar r = mag(rib);
            if (r < VSMALL) continue;
            sum +=
                s.mb[b]*W.dWdr(r, 0.5*(s.h[i] + s.hb[b]))/r*(s.U[i] & rib);
        }
        drhodt[i] += sum;
    }
}
