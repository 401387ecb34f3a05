/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.
\*---------------------------------------------------------------------------*/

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
