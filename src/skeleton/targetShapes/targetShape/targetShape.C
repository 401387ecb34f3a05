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

#include "targetShape.H"
#include "selectModel.H"
#include "OFstream.H"
#include "OSspecific.H"

namespace Foam
{
    defineTypeNameAndDebug(targetShape, 0);
    defineRunTimeSelectionTable(targetShape, dictionary);
}


Foam::autoPtr<Foam::targetShape> Foam::targetShape::New(const dictionary& dict)
{
    return selectModel<targetShape>(dict, "shape");
}


Foam::UPtrList<const Foam::targetShape> Foam::targetShape::pieces() const
{
    UPtrList<const targetShape> p(1);
    p.set(0, this);
    return p;
}


void Foam::targetShape::writeSTL(const scalar size, const fileName& file) const
{
    pointField P;
    faceList F;
    meshSurface(size, P, F);
    mkDir(file.path());
    const fileName tmp(file + ".tmp");
    {
        OFstream os(tmp);
        os.precision(12);
        os  << "solid " << file.nameLessExt() << nl;
        for (const face& t : F)
        {
            const vector n = (P[t[1]] - P[t[0]]) ^ (P[t[2]] - P[t[0]]);
            const vector u = n/max(mag(n), VSMALL);
            os  << "  facet normal " << u.x() << ' ' << u.y() << ' ' << u.z() << nl
                << "    outer loop" << nl;
            for (const label i : t)
            {
                os  << "      vertex " << P[i].x() << ' ' << P[i].y() << ' ' << P[i].z() << nl;
            }
            os  << "    endloop" << nl << "  endfacet" << nl;
        }
        os  << "endsolid " << file.nameLessExt() << nl;
    }
    Foam::mv(tmp, file);
}


// ************************************************************************* //
