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
#include "meshArena.H"
#include <sys/mman.h>

// Before any CGAL header: the mesher's containers take their memory from
// the arena, so its address-ordered queues repeat (meshArena.H)
#define CGAL_ALLOCATOR(T) Foam::meshArenaAllocator<T>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Random.h>
#include <functional>
#include <vector>
#include <array>

char* Foam::meshArena::base_ = nullptr;
std::size_t Foam::meshArena::used_ = 0;
std::size_t Foam::meshArena::size_ = std::size_t(8) << 30;


void* Foam::meshArena::allocate(std::size_t n)
{
    if (!base_)
    {
        void* p = mmap
        (
            nullptr, size_, PROT_READ | PROT_WRITE,
            MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0
        );
        if (p == MAP_FAILED) throw std::bad_alloc();
        base_ = static_cast<char*>(p);
    }
    const std::size_t a = alignof(std::max_align_t);
    const std::size_t start = (used_ + a - 1)/a*a;
    if (start + n > size_) throw std::bad_alloc();
    used_ = start + n;
    return base_ + start;
}


void Foam::targetShape::meshSurface
(
    const scalar size,
    pointField& points,
    faceList& faces
) const
{
    using Tr = CGAL::Surface_mesh_default_triangulation_3;
    using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
    using GT = Tr::Geom_traits;
    using Function = std::function<GT::FT(GT::Point_3)>;
    using Surface = CGAL::Implicit_surface_3<GT, Function>;

    DynamicList<point> P;
    DynamicList<face> F;
    // The mesher seeds itself from CGAL's default generator: fix it so the
    // same dictionary gives the same surface
    CGAL::get_default_random() = CGAL::Random(0);
    for (const targetShape& piece : pieces())
    {
        meshArena::rewind();
        Tr tr;
        C2t3 c2t3(tr);
        const auto b = piece.bounds();
        const point c = piece.inside();
        // The mesher's sphere must be centred inside the solid
        const scalar R = mag(b.first - c) + b.second;
        const Function fn = [&piece](GT::Point_3 p)
        {
            return GT::FT(piece.f(point(p.x(), p.y(), p.z())));
        };
        Surface surface(fn, GT::Sphere_3(GT::Point_3(c.x(), c.y(), c.z()), sqr(1.01*R)), 1e-6*size);
        // Facet angle >= 30 deg, radius <= size, distance to the surface <= size/20
        CGAL::Surface_mesh_default_criteria_3<Tr> criteria(30, size, 0.05*size);
        CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag());

        CGAL::Surface_mesh<GT::Point_3> mesh;
        CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, mesh);
        const label offset = P.size();
        for (const auto v : mesh.vertices())
        {
            const auto& p = mesh.point(v);
            P.append(point(p.x(), p.y(), p.z()));
        }
        for (const auto f : mesh.faces())
        {
            face t(3);
            label i = 0;
            for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
            {
                t[i++] = offset + label(v.idx());
            }
            F.append(t);
        }
    }
    points.transfer(P);
    faces.transfer(F);
}


// ************************************************************************* //
