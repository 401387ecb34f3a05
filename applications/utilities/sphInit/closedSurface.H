/*---------------------------------------------------------------------------*\
Class
    closedSurface

Description
    A closed triangle surface (STL, OBJ, OFF, PLY) read and tested with
    CGAL: the soup is oriented into a Surface_mesh, rejected unless it is
    closed, and points are classified with Side_of_triangle_mesh (an AABB
    tree). Kept free of OpenFOAM headers so CGAL compiles on its own.

SourceFiles
    closedSurface.C

\*---------------------------------------------------------------------------*/

#ifndef closedSurface_H
#define closedSurface_H

#include <array>
#include <memory>
#include <string>

class closedSurface
{
    struct impl;
    std::unique_ptr<impl> impl_;

public:

    //- Read the file; on failure error() says why and valid() is false
    explicit closedSurface(const std::string& file);
    ~closedSurface();

    bool valid() const;
    const std::string& error() const;

    //- Bounding box corners
    std::array<double, 3> min() const;
    std::array<double, 3> max() const;

    //- Strictly inside (points on the surface count as outside)
    bool inside(const std::array<double, 3>& p) const;
};

#endif
