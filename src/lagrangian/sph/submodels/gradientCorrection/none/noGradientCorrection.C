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

#include "noGradientCorrection.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace gradientCorrectionModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(gradientCorrectionModel, none, dictionary);
}
}
