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

#include "skeletonVtkWriter.H"
#include "OFstream.H"
#include "OSspecific.H"

namespace
{

using namespace Foam;

void header(OFstream& os, const std::string& title)
{
    os  << "# vtk DataFile Version 3.0\n" << title.c_str() << "\nASCII\n"
        << "DATASET POLYDATA\n";
}

void points(OFstream& os, const UList<point>& P)
{
    os  << "POINTS " << P.size() << " double\n";
    for (const point& p : P)
    {
        os  << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
}

template<class T>
void scalars(OFstream& os, const char* name, const char* type, const UList<T>& v)
{
    os  << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (const T& x : v) os << x << '\n';
}

//- Write through a temporary file, renamed when complete
template<class Body>
fileName writeFile(const fileName& file, const Body& body)
{
    const fileName tmp(file + ".tmp");
    {
        OFstream os(tmp);
        os.precision(10);
        body(os);
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << tmp << exit(FatalError);
        }
    }
    Foam::mv(tmp, file);
    return file;
}

} // End anonymous namespace


Foam::List<Foam::fileName> Foam::skeletonVtkWriter::write
(
    const skeleton& s,
    const fileName& base
)
{
    mkDir(base.path());
    const List<skeleton::node>& nodes = s.nodes();
    List<fileName> files(2);

    files[0] = writeFile
    (
        base + "_graph.vtk",
        [&](OFstream& os)
        {
            header(os, "skeleton " + s.model() + " graph");
            pointField P(nodes.size());
            labelList type(nodes.size()), level(nodes.size());
            scalarList size(nodes.size());
            forAll(nodes, i)
            {
                P[i] = nodes[i].position;
                type[i] = label(nodes[i].type);
                level[i] = nodes[i].level;
                size[i] = nodes[i].size;
            }
            points(os, P);
            os  << "VERTICES " << nodes.size() << ' ' << 2*nodes.size() << '\n';
            forAll(nodes, i) os << "1 " << i << '\n';
            os  << "LINES " << s.edges().size() << ' ' << 3*s.edges().size() << '\n';
            for (const labelPair& e : s.edges())
            {
                os  << "2 " << e.first() << ' ' << e.second() << '\n';
            }
            os  << "POINT_DATA " << nodes.size() << '\n';
            scalars(os, "type", "int", type);
            scalars(os, "level", "int", level);
            scalars(os, "size", "double", size);
            os  << "VECTORS tangent double\n";
            for (const skeleton::node& n : nodes)
            {
                os  << n.tangent.x() << ' ' << n.tangent.y() << ' ' << n.tangent.z() << '\n';
            }
        }
    );

    files[1] = writeFile
    (
        base + "_contours.vtk",
        [&](OFstream& os)
        {
            header(os, "skeleton " + s.model() + " contours");
            DynamicList<point> P;
            DynamicList<label> node, level;
            label nConn = 0;
            forAll(nodes, i)
            {
                for (const pointField& loop : nodes[i].contours)
                {
                    P.append(loop);
                    node.append(i);
                    level.append(nodes[i].level);
                    nConn += loop.size() + 2;
                }
            }
            points(os, P);
            os  << "LINES " << node.size() << ' ' << nConn << '\n';
            label start = 0;
            forAll(nodes, i)
            {
                for (const pointField& loop : nodes[i].contours)
                {
                    // Closed: repeat the first point
                    os  << loop.size() + 1;
                    forAll(loop, k) os << ' ' << start + k;
                    os  << ' ' << start << '\n';
                    start += loop.size();
                }
            }
            os  << "CELL_DATA " << node.size() << '\n';
            scalars(os, "node", "int", node);
            scalars(os, "level", "int", level);
        }
    );
    return files;
}


// ************************************************************************* //
