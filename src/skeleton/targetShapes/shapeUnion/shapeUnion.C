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

#include "shapeUnion.H"
#include "keywords.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace targetShapes
{
    defineTypeNameAndDebug(shapeUnion, 0);
    addToRunTimeSelectionTable(targetShape, shapeUnion, dictionary);
}
}


namespace
{

//- Smallest sphere round a set of spheres (centre at their mean)
std::pair<Foam::point, Foam::scalar> enclose
(
    const Foam::UPtrList<const Foam::targetShape>& shapes
)
{
    using namespace Foam;
    point c(Zero);
    for (const targetShape& s : shapes) c += s.bounds().first;
    c /= shapes.size();
    scalar r = 0;
    for (const targetShape& s : shapes)
    {
        r = max(r, mag(s.bounds().first - c) + s.bounds().second);
    }
    return {c, r};
}

} // End anonymous namespace


Foam::scalar Foam::targetShapes::shapeUnion::group::f(const point& p) const
{
    scalar v = VGREAT;
    for (const targetShape& s : members_) v = min(v, s.f(p));
    return v;
}


std::pair<Foam::point, Foam::scalar>
Foam::targetShapes::shapeUnion::group::bounds() const
{
    return enclose(members_);
}


Foam::targetShapes::shapeUnion::shapeUnion(const dictionary& dict)
{
    const List<dictionary> shapeDicts(keywords::dictList(dict, "shapes"));
    if (shapeDicts.empty())
    {
        FatalIOErrorInFunction(dict)
            << "shapes: a union needs at least one shape" << exit(FatalIOError);
    }
    members_.setSize(shapeDicts.size());
    forAll(shapeDicts, i)
    {
        members_.set(i, targetShape::New(shapeDicts[i]));
        keywords::check(shapeDicts[i]);
    }

    // Pieces: members connected through touching bounding spheres
    const label n = members_.size();
    labelList piece(n, -1);
    label nPieces = 0;
    for (label seed = 0; seed < n; ++seed)
    {
        if (piece[seed] >= 0) continue;
        DynamicList<label> stack(1, seed);
        piece[seed] = nPieces;
        while (stack.size())
        {
            const label i = stack.remove();
            const auto bi = members_[i].bounds();
            for (label j = 0; j < n; ++j)
            {
                const auto bj = members_[j].bounds();
                if (piece[j] < 0 && mag(bi.first - bj.first) < bi.second + bj.second)
                {
                    piece[j] = nPieces;
                    stack.append(j);
                }
            }
        }
        ++nPieces;
    }
    // Group 0 is the whole union (for f); then one group per piece
    UPtrList<const targetShape> all(n);
    forAll(members_, i) all.set(i, &members_[i]);
    groups_.setSize(nPieces + 1);
    groups_.set(0, new group(all));
    for (label p = 0; p < nPieces; ++p)
    {
        DynamicList<label> ids;
        forAll(piece, i) if (piece[i] == p) ids.append(i);
        UPtrList<const targetShape> m(ids.size());
        forAll(ids, k) m.set(k, &members_[ids[k]]);
        groups_.set(p + 1, new group(m));
    }
}


std::pair<Foam::point, Foam::scalar>
Foam::targetShapes::shapeUnion::bounds() const
{
    return groups_[0].bounds();
}


Foam::UPtrList<const Foam::targetShape>
Foam::targetShapes::shapeUnion::pieces() const
{
    UPtrList<const targetShape> p(groups_.size() - 1);
    for (label i = 1; i < groups_.size(); ++i) p.set(i - 1, &groups_[i]);
    return p;
}


// ************************************************************************* //
