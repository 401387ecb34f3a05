#include "closedSurface.H"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

struct closedSurface::impl
{
    Mesh mesh;
    std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
    std::string error;
    CGAL::Bbox_3 bbox;
};


closedSurface::closedSurface(const std::string& file)
:
    impl_(new impl)
{
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    if (!CGAL::IO::read_polygon_soup(file, points, polygons) || polygons.empty())
    {
        impl_->error = "cannot read a triangle surface from " + file;
        return;
    }
    // STL repeats vertices per facet: merge them before orienting
    PMP::repair_polygon_soup(points, polygons);
    if (!PMP::orient_polygon_soup(points, polygons))
    {
        impl_->error = file + " is not an orientable manifold surface";
        return;
    }
    PMP::polygon_soup_to_polygon_mesh(points, polygons, impl_->mesh);
    if (!CGAL::is_closed(impl_->mesh))
    {
        impl_->error = file + " is not closed (it has boundary edges)";
        return;
    }
    impl_->side.reset(new CGAL::Side_of_triangle_mesh<Mesh, K>(impl_->mesh));
    impl_->bbox = CGAL::Polygon_mesh_processing::bbox(impl_->mesh);
}


closedSurface::~closedSurface() = default;

bool closedSurface::valid() const { return bool(impl_->side); }

const std::string& closedSurface::error() const { return impl_->error; }

std::array<double, 3> closedSurface::min() const
{
    return {impl_->bbox.xmin(), impl_->bbox.ymin(), impl_->bbox.zmin()};
}

std::array<double, 3> closedSurface::max() const
{
    return {impl_->bbox.xmax(), impl_->bbox.ymax(), impl_->bbox.zmax()};
}

bool closedSurface::inside(const std::array<double, 3>& p) const
{
    return
        (*impl_->side)(K::Point_3(p[0], p[1], p[2]))
     == CGAL::ON_BOUNDED_SIDE;
}
