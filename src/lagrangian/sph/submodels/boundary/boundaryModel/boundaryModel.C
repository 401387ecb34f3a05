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
    // The self pair (r = 0) never occurs: fluid and boundary are apart
    addWallSums
    (
        s, rho,
        [&](label, label b, const vector&, scalar r, scalar hi, scalar hb)
        {
            return s.mb[b]*W.W(r, hi, hb);
        }
    );
}


void Foam::boundaryModel::addDensityRate
(
    const sphFluidState& s,
    const sphKernelTable& W,
    scalarField& drhodt
) const
{
    addWallSums
    (
        s, drhodt,
        [&](label i, label b, const vector& rib, scalar r, scalar hi, scalar hb)
        {
            return s.mb[b]*W.dWdr(r, hi, hb)/r*(s.U[i] & rib);
        }
    );
}
