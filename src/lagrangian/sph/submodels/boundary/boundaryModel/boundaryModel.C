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
        forWallPairs
        (
            s, i,
            [&](label b, const vector&, scalar r, scalar h)
            {
                sum += s.mb[b]*W.W(r, h);
            }
        );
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
        forWallPairs
        (
            s, i,
            [&](label b, const vector& rib, scalar r, scalar h)
            {
                if (r > VSMALL) sum += s.mb[b]*W.dWdr(r, h)/r*(s.U[i] & rib);
            }
        );
        drhodt[i] += sum;
    }
}
