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

#include "targetSurfaceCGAL.H"
#include "OSspecific.H"
#include <cfenv>
#include <cmath>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace
{

// OpenFOAM traps floating-point exceptions (FOAM_SIGFPE); CGAL's readers
// and repair steps compute with whatever bytes a file holds. Traps off in
// scope, flags cleared and traps restored after
class fpeTrapsOff
{
    std::fenv_t env_;
public:
    fpeTrapsOff() { std::feholdexcept(&env_); }
    ~fpeTrapsOff() { std::feclearexcept(FE_ALL_EXCEPT); std::fesetenv(&env_); }
};

} // End anonymous namespace

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::targetSurface::targetSurface
(
    const fileName& file,
    const dictionary& dict,
    const word& keyword
)
:
    cgal_(new cgal),
    file_(file)
{
    auto fail = [&](const std::string& why)
    {
        FatalIOErrorInFunction(dict)
            << "Surface " << file << " (keyword '" << keyword << "'): "
            << why.c_str() << exit(FatalIOError);
    };

    if (!isFile(file))
    {
        fail("no such file (surfaces are read from constant/triSurface)");
    }
    const fpeTrapsOff noTraps;
    std::vector<cgal::Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    if (!CGAL::IO::read_polygon_soup(file, points, polygons) || polygons.empty())
    {
        fail("cannot read triangles from it (STL, OBJ, OFF or PLY)");
    }
    for (const cgal::Point& p : points)
    {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        {
            fail("a vertex is not a finite number (a damaged file?)");
        }
        // Beyond this the AABB tree's squared distances overflow
        if (std::abs(p.x()) > 1e100 || std::abs(p.y()) > 1e100 || std::abs(p.z()) > 1e100)
        {
            fail("a vertex lies beyond 1e100 (a damaged file?)");
        }
    }
    // STL repeats every vertex per facet: merge before testing topology
    PMP::repair_polygon_soup(points, polygons);
    if (!PMP::orient_polygon_soup(points, polygons))
    {
        fail("not a manifold surface (an edge or a vertex is shared by"
             " more than one sheet)");
    }
    PMP::polygon_soup_to_polygon_mesh(points, polygons, cgal_->mesh);
    if (!CGAL::is_closed(cgal_->mesh))
    {
        fail("not closed (it has boundary edges): a target must enclose a volume");
    }
    // Outward normals, nested pieces included: volumes and inside tests rely on it
    PMP::orient_to_bound_a_volume(cgal_->mesh);
    {
        auto fcc = cgal_->mesh.add_property_map<cgal::Mesh::Face_index, std::size_t>("f:cc").first;
        cgal_->nComponents = PMP::connected_components(cgal_->mesh, fcc);
        cgal_->mesh.remove_property_map(fcc);
    }

    cgal_->faces.reset
    (
        new cgal::FaceTree(faces(cgal_->mesh).first, faces(cgal_->mesh).second, cgal_->mesh)
    );
    cgal_->faces->accelerate_distance_queries();
    cgal_->side.reset(new cgal::Side(*cgal_->faces));
    cgal_->slicer.reset(new cgal::Slicer(cgal_->mesh));
}


Foam::targetSurface::~targetSurface() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::targetSurface::nTriangles() const
{
    return cgal_->mesh.number_of_faces();
}


Foam::label Foam::targetSurface::nPoints() const
{
    return cgal_->mesh.number_of_vertices();
}


Foam::boundBox Foam::targetSurface::bounds() const
{
    const CGAL::Bbox_3 b = PMP::bbox(cgal_->mesh);
    return boundBox(point(b.xmin(), b.ymin(), b.zmin()), point(b.xmax(), b.ymax(), b.zmax()));
}


Foam::label Foam::targetSurface::nComponents() const
{
    return cgal_->nComponents;
}


std::pair<Foam::scalar, Foam::scalar>
Foam::targetSurface::heightRange(const vector& d) const
{
    scalar lo = VGREAT, hi = -VGREAT;
    for (const auto v : cgal_->mesh.vertices())
    {
        const scalar z = d & cgal::toFoam(cgal_->mesh.point(v));
        lo = min(lo, z);
        hi = max(hi, z);
    }
    return {lo, hi};
}


Foam::scalar Foam::targetSurface::volume() const
{
    return PMP::volume(cgal_->mesh);
}


bool Foam::targetSurface::inside(const point& p) const
{
    return (*cgal_->side)(cgal::toCGAL(p)) == CGAL::ON_BOUNDED_SIDE;
}


Foam::scalar Foam::targetSurface::signedDistance(const point& p) const
{
    const scalar d = Foam::sqrt(cgal_->faces->squared_distance(cgal::toCGAL(p)));
    return inside(p) ? -d : d;
}


Foam::point Foam::targetSurface::nearest(const point& p) const
{
    return cgal::toFoam(cgal_->faces->closest_point(cgal::toCGAL(p)));
}


Foam::List<Foam::pointField> Foam::targetSurface::slice
(
    const vector& n,
    const scalar c
) const
{
    std::vector<std::vector<cgal::Point>> lines;
    (*cgal_->slicer)(cgal::Kernel::Plane_3(n.x(), n.y(), n.z(), -c), std::back_inserter(lines));

    List<pointField> loops(lines.size());
    forAll(loops, i)
    {
        const auto& line = lines[i];
        // A closed polyline repeats its first point last
        label np = line.size();
        if (np > 1 && line.front() == line.back()) --np;
        loops[i].setSize(np);
        for (label k = 0; k < np; ++k) loops[i][k] = cgal::toFoam(line[k]);
    }
    return loops;
}


// ************************************************************************* //
