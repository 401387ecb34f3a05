/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Struct
    Foam::targetSurface::cgal

Description
    What a targetSurface holds in CGAL terms: the Surface_mesh (Epick), an
    AABB tree of its faces (distances, face location), the inside tester and
    a plane slicer sharing one edge tree. Include only in .C files that
    need CGAL.

\*---------------------------------------------------------------------------*/

#ifndef targetSurfaceCGAL_H
#define targetSurfaceCGAL_H

#include "targetSurface.H"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Polygon_mesh_slicer.h>

namespace Foam
{

struct targetSurface::cgal
{
    using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
    using Point = Kernel::Point_3;
    using Mesh = CGAL::Surface_mesh<Point>;
    using FacePrimitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
    using FaceTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, FacePrimitive>>;
    using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
    using Slicer = CGAL::Polygon_mesh_slicer<Mesh, Kernel>;

    Mesh mesh;
    std::unique_ptr<FaceTree> faces;
    std::unique_ptr<Side> side;
    std::unique_ptr<Slicer> slicer;
    label nComponents = 0;

    static Point toCGAL(const point& p) { return Point(p.x(), p.y(), p.z()); }
    static point toFoam(const Point& p) { return point(p.x(), p.y(), p.z()); }

    //- The face nearest to p (p on the surface: the face containing it)
    Mesh::Face_index locate(const point& p) const
    {
        return faces->closest_point_and_primitive(toCGAL(p)).second;
    }
};

} // End namespace Foam

#endif
