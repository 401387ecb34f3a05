/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

    All of the check's CGAL (Polygon Mesh Processing's self-intersection
    test, the per-shell inside tests) is in this one file.
\*---------------------------------------------------------------------------*/

#include "surfaceCheck.H"
#include "targetSurfaceCGAL.H"

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/intersections.h>
#include <boost/variant/get.hpp>
#include <cfenv>
#include <sstream>
#include <vector>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace
{

using cgal = Foam::targetSurface::cgal;
using Mesh = cgal::Mesh;
using Face = Mesh::Face_index;
using Point = cgal::Point;
using Triangle = cgal::Kernel::Triangle_3;

// As in targetSurface.C: OpenFOAM traps floating-point exceptions, CGAL's
// filtered predicates compute with whatever the file holds
class fpeTrapsOff
{
    std::fenv_t env_;
public:
    fpeTrapsOff() { std::feholdexcept(&env_); }
    ~fpeTrapsOff() { std::feclearexcept(FE_ALL_EXCEPT); std::fesetenv(&env_); }
};

Triangle triangle(const Mesh& m, const Face f)
{
    const auto h = m.halfedge(f);
    return Triangle
    (
        m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))
    );
}

std::string str(const Point& p)
{
    std::ostringstream os;
    os.precision(6);
    os << '(' << p.x() << ' ' << p.y() << ' ' << p.z() << ')';
    return os.str();
}

//- A point where triangles a and b meet: the mean of where each one's
//  edges cut the other (CGAL 5.5's triangle-triangle construction misses
//  some crossings that its predicate finds); a's centroid if none
Point meeting(const Mesh& m, const Face a, const Face b)
{
    const Triangle A = triangle(m, a), B = triangle(m, b);
    const Point c = CGAL::centroid(A[0], A[1], A[2]);
    if (a == b) return c;
    double x = 0, y = 0, z = 0;
    int n = 0;
    auto add = [&](const Point& p) { x += p.x(); y += p.y(); z += p.z(); ++n; };
    for (int k = 0; k < 2; ++k)
    {
        const Triangle& S = k ? B : A;
        const Triangle& T = k ? A : B;
        for (int e = 0; e < 3; ++e)
        {
            const auto cut =
                CGAL::intersection(cgal::Kernel::Segment_3(S[e], S[(e + 1) % 3]), T);
            if (!cut) continue;
            if (const Point* p = boost::get<Point>(&*cut))
            {
                add(*p);
            }
            else if (const auto* q = boost::get<cgal::Kernel::Segment_3>(&*cut))
            {
                add(CGAL::midpoint(q->source(), q->target()));
            }
        }
    }
    return n ? Point(x/n, y/n, z/n) : c;
}


//- Shell (edge-connected piece) of every face, numbered in face order
std::vector<std::size_t> shellsOf(const Mesh& m, std::size_t& nShells)
{
    const std::size_t none = std::size_t(-1);
    std::vector<std::size_t> shell(m.num_faces(), none);
    std::vector<Face> stack;
    nShells = 0;
    for (const Face f0 : m.faces())
    {
        if (shell[f0] != none) continue;
        shell[f0] = nShells;
        stack.assign(1, f0);
        while (!stack.empty())
        {
            const Face f = stack.back();
            stack.pop_back();
            for (const auto h : CGAL::halfedges_around_face(m.halfedge(f), m))
            {
                const Face g = m.face(m.opposite(h));
                if (g != Mesh::null_face() && shell[g] == none)
                {
                    shell[g] = nShells;
                    stack.push_back(g);
                }
            }
        }
        ++nShells;
    }
    return shell;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::surfaceCheck::problem
(
    const targetSurface& surf,
    const shells allowed
)
{
    const Mesh& m = surf.mesh().mesh;
    const fpeTrapsOff noTraps;
    std::ostringstream os;

    if (!CGAL::is_triangle_mesh(m))
    {
        os  << "it has faces that are not triangles: triangulate it"
            << " (a target is a closed triangle surface)";
        return os.str();
    }

    std::size_t nShells = 0;
    const std::vector<std::size_t> shell = shellsOf(m, nShells);

    // Crossing or touching triangles (a degenerate one is paired with
    // itself), searched for in full only when there are any
    if (PMP::does_self_intersect(m))
    {
        std::vector<std::pair<Face, Face>> pairs;
        PMP::self_intersections(m, std::back_inserter(pairs));
        const std::pair<Face, Face>* degenerate = nullptr;
        const std::pair<Face, Face>* own = nullptr;
        const std::pair<Face, Face>* across = nullptr;
        std::size_t nOwn = 0, nAcross = 0;
        for (const auto& fp : pairs)
        {
            if (fp.first == fp.second)
            {
                if (!degenerate) degenerate = &fp;
            }
            else if (shell[fp.first] == shell[fp.second])
            {
                if (!own) own = &fp;
                ++nOwn;
            }
            else
            {
                if (!across) across = &fp;
                ++nAcross;
            }
        }
        if (degenerate)
        {
            const Face f = degenerate->first;
            os  << "triangle " << std::size_t(f) << " is degenerate (no area) at "
                << str(meeting(m, f, f)) << ": remove it or repair the mesh";
            return os.str();
        }
        if (own)
        {
            Face a = own->first, b = own->second;
            if (b < a) std::swap(a, b);
            os  << "it self-intersects: " << nOwn << " pair(s) of triangles of"
                << " shell " << shell[a] << " cross or touch, first triangles "
                << std::size_t(a) << " and " << std::size_t(b) << " at point "
                << str(meeting(m, a, b)) << ". A solid's boundary must not"
                << " cross itself: repair the mesh (remove the crossing part,"
                << " or remesh it in the modeller), or build the shape with"
                << " targetShape";
            return os.str();
        }
        if (across)
        {
            Face a = across->first, b = across->second;
            if (shell[b] < shell[a]) std::swap(a, b);
            os  << "shells " << shell[a] << " and " << shell[b]
                << " intersect (triangles " << std::size_t(a) << " and "
                << std::size_t(b) << " at point " << str(meeting(m, a, b))
                << "; " << nAcross << " crossing pair(s) in all). Separate"
                << " closed pieces of one surface must not cross or touch:"
                << " join them into one closed surface (a boolean union in"
                << " the modeller, or targetShape's union) or move them apart";
            return os.str();
        }
    }

    if (nShells > 1 && allowed == oneShell)
    {
        os  << "it has " << nShells << " shells (separate closed pieces) and"
            << " this reader takes one: join them into one closed surface or"
            << " give each its own file";
        return os.str();
    }

    // Nested shells. No two shells meet (checked above), so a shell is
    // inside another exactly when one of its vertices is; only shells whose
    // bounding box holds the other's are tested
    if (nShells > 1)
    {
        std::vector<std::vector<Face>> facesOf(nShells);
        std::vector<CGAL::Bbox_3> box(nShells);
        for (const Face f : m.faces())
        {
            facesOf[shell[f]].push_back(f);
            box[shell[f]] += triangle(m, f).bbox();
        }
        auto holds = [](const CGAL::Bbox_3& a, const CGAL::Bbox_3& b)
        {
            return a.xmin() <= b.xmin() && b.xmax() <= a.xmax()
                && a.ymin() <= b.ymin() && b.ymax() <= a.ymax()
                && a.zmin() <= b.zmin() && b.zmax() <= a.zmax();
        };
        for (std::size_t i = 0; i < nShells; ++i)
        {
            std::unique_ptr<cgal::FaceTree> tree;
            std::unique_ptr<cgal::Side> side;
            for (std::size_t j = 0; j < nShells; ++j)
            {
                if (j == i || !holds(box[i], box[j])) continue;
                if (!side)
                {
                    tree.reset(new cgal::FaceTree(facesOf[i].begin(), facesOf[i].end(), m));
                    side.reset(new cgal::Side(*tree));
                }
                const Point p = m.point(m.target(m.halfedge(facesOf[j].front())));
                if ((*side)(p) != CGAL::ON_UNBOUNDED_SIDE)
                {
                    os  << "shell " << j << " lies inside shell " << i
                        << " (its vertex " << str(p) << "). A cavity or a"
                        << " piece inside a piece is not a target: remove the"
                        << " inner shell, or join the two into one closed"
                        << " surface";
                    return os.str();
                }
            }
        }
    }

    return "";
}


void Foam::surfaceCheck::check
(
    const targetSurface& surf,
    const dictionary& dict,
    const word& keyword,
    const shells allowed
)
{
    const std::string why = problem(surf, allowed);
    if (!why.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Surface " << surf.file() << " (keyword '" << keyword << "'): "
            << why.c_str() << exit(FatalIOError);
    }
}


// ************************************************************************* //
