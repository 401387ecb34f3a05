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

#include "wallCloudWriter.H"
#include "passiveParticleCloud.H"
#include "tetIndices.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "IOField.H"

Foam::wallCloudWriter::wallCloudWriter
(
    const polyMesh& mesh,
    const UList<point>& x
)
:
    mesh_(mesh)
{
    const label n = x.size();
    const label me = Pstream::myProcNo();
    labelList cell(n, -1);
    scalarField dist(n, GREAT);
    (void)mesh_.tetBasePtIs();
    const auto& tree = mesh_.cellTree();
    const scalar reach = sqr(GREAT);
    for (label b = 0; b < n; ++b)
    {
        const pointIndexHit hit = tree.findNearest(x[b], reach);
        if (hit.hit())
        {
            cell[b] = hit.index();
            dist[b] = magSqr(mesh_.cellCentres()[cell[b]] - x[b]);
        }
    }
    // The nearest cell centre over all processors, then the lowest rank
    // that has it
    labelList owner(n, me);
    if (Pstream::parRun())
    {
        scalarField best(dist);
        Pstream::listCombineGather(best, minEqOp<scalar>());
        Pstream::listCombineScatter(best);
        forAll(owner, b)
        {
            if (cell[b] < 0 || dist[b] > best[b]) owner[b] = Pstream::nProcs();
        }
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
    }

    DynamicList<label> written(n);
    for (label b = 0; b < n; ++b)
    {
        if (owner[b] == me && cell[b] >= 0) written.append(b);
    }
    written_.transfer(written);
    const label m = written_.size();
    cell_.setSize(m);
    tetFace_.setSize(m);
    tetPt_.setSize(m);
    coords_.setSize(m);
    forAll(written_, k)
    {
        const label b = written_[k];
        const label celli = cell[b];
        // The cell's tet the point is least far outside of: the best
        // conditioned extrapolation (inside one: all coordinates >= 0)
        scalar bestOut = -GREAT;
        for (const label facei : mesh_.cells()[celli])
        {
            const label nTets = mesh_.faces()[facei].size() - 2;
            for (label tetPti = 1; tetPti <= nTets; ++tetPti)
            {
                const tetIndices tet(celli, facei, tetPti);
                const barycentric c = tet.tet(mesh_).pointToBarycentric(x[b]);
                const scalar out = min(min(c.a(), c.b()), min(c.c(), c.d()));
                if (out > bestOut)
                {
                    bestOut = out;
                    cell_[k] = celli;
                    tetFace_[k] = facei;
                    tetPt_[k] = tetPti;
                    coords_[k] = c;
                }
            }
        }
    }
}


void Foam::wallCloudWriter::write
(
    const word& name,
    const HashTable<const scalarField*>& scalars,
    const HashTable<const vectorField*>& vectors
) const
{
    passiveParticleCloud cloud(mesh_, name, IDLList<passiveParticle>());
    forAll(written_, k)
    {
        passiveParticle* p = new passiveParticle
        (
            mesh_, coords_[k], cell_[k], tetFace_[k], tetPt_[k]
        );
        p->origId() = written_[k];
        cloud.addParticle(p);
    }
    cloud.write();

    // Every processor writes the same fields (empty ones write nothing)
    const bool valid = written_.size() > 0;
    auto writeFields = [&](const auto& table)
    {
        for (const word& field : table.sortedToc())
        {
            const auto& values = *table[field];
            using T = typename std::decay<decltype(values[0])>::type;
            if (returnReduce(values.empty(), orOp<bool>())) continue;
            IOField<T>
            (
                cloud.fieldIOobject(field, IOobject::NO_READ),
                Field<T>(values, written_)
            ).write(valid);
        }
    };
    writeFields(scalars);
    writeFields(vectors);
}
