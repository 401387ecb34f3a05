/*---------------------------------------------------------------------------*\
    sphFoam: controllable SPH fluids for OpenFOAM
    Copyright (C) 2026 The sphFoam authors
-------------------------------------------------------------------------------
License
    This file is part of sphFoam, free software under the GNU General
    Public License version 3 or (at your option) any later version, as
    published by the Free Software Foundation, like the OpenFOAM it links
    to. It comes without any warranty; see LICENSE.

Description
    sphInit's regions, in the order given: each entry of `regions` a box,
    sphere, cylinder, closed surface or Gaussian blob, its particles
    appended to s on the lattice (or drawn, for a Gaussian), each region's
    count estimated against the memory before it is filled.

\*---------------------------------------------------------------------------*/

const dictionary& regions = keywords::subDict(initDict, "regions");
for (const entry& e : regions)
{
    // Each entry is a region (a value here is refused as one)
    const dictionary& rd = keywords::subDict(regions, e.keyword());
    const word type(keywords::get<word>(rd, "type"));
    const vector U(keywords::getOrDefault<vector>(rd, "U", Zero));
    const label n0 = s.x.size();

    if (!regionTypes.found(type))
    {
        FatalIOErrorInFunction(rd)
            << "Unknown region type " << type << nl << nl
            << "Valid region types :" << nl << regionTypes
            << exit(FatalIOError);
    }

    if (type == "gaussian")
    {
        const point c(keywords::get<point>(rd, "centre"));
        const scalar sigma = keywords::get<scalar>(rd, "sigma");
        const label n = keywords::get<label>(rd, "n");
        if (sigma <= 0 || n < 1)
        {
            FatalIOErrorInFunction(rd)
                << "sigma must be positive and n >= 1" << exit(FatalIOError);
        }
        checkMemory(rd, e.keyword(), n);
        const scalar m =
            keywords::found(rd, "mass") ? keywords::get<scalar>(rd, "mass")
          : keywords::get<scalar>(rd, "totalMass")/n;
        if (!(m > 0))
        {
            FatalIOErrorInFunction(rd)
                << (keywords::found(rd, "mass") ? "mass " : "totalMass ")
                << (keywords::found(rd, "mass") ? m : m*n)
                << " must be positive (kg: each particle's, or the"
                << " region's)" << exit(FatalIOError);
        }
        for (label i = 0; i < n; ++i)
        {
            s.x.append(project(c + sigma*rnd.GaussNormal<vector>()));
            s.U.append(U);
            s.m.append(m);
        }
    }
    else
    {
        // Inside test and bounding box of the region
        std::function<bool(const point&)> inside;
        boundBox rb;
        autoPtr<targetSurface> surf;
        if (type == "box")
        {
            rb = boundBox(keywords::get<point>(rd, "min"), keywords::get<point>(rd, "max"));
            for (direction d = 0; d < 3; ++d)
            {
                if (label(d) != emptyDir && !(rb.min()[d] < rb.max()[d]))
                {
                    FatalIOErrorInFunction(rd)
                        << "min " << rb.min() << " must lie below max "
                        << rb.max() << " in every direction of the run"
                        << exit(FatalIOError);
                }
            }
            inside = [rb](const point& p) { return rb.contains(p); };
        }
        else if (type == "sphere")
        {
            const point c(keywords::get<point>(rd, "centre"));
            const scalar r = keywords::get<scalar>(rd, "radius");
            if (!(r > 0))
            {
                FatalIOErrorInFunction(rd)
                    << "radius " << r << " must be positive" << exit(FatalIOError);
            }
            rb = boundBox(c - r*vector::one, c + r*vector::one);
            inside = [=](const point& p)
            {
                vector d = p - c;
                if (emptyDir >= 0) d[emptyDir] = 0;
                return magSqr(d) < r*r;
            };
        }
        else if (type == "cylinder")
        {
            const point p1(keywords::get<point>(rd, "p1")), p2(keywords::get<point>(rd, "p2"));
            const scalar r = keywords::get<scalar>(rd, "radius");
            const vector ax = p2 - p1;
            if (!(r > 0) || !(mag(ax) > 0))
            {
                FatalIOErrorInFunction(rd)
                    << "a cylinder needs radius > 0 and p1 != p2 (its axis),"
                    << " not radius " << r << ", p1 " << p1 << ", p2 " << p2
                    << exit(FatalIOError);
            }
            rb = boundBox(min(p1, p2) - r*vector::one, max(p1, p2) + r*vector::one);
            inside = [=](const point& p)
            {
                const scalar t = ((p - p1) & ax)/magSqr(ax);
                return t >= 0 && t <= 1 && magSqr(p - p1 - t*ax) < r*r;
            };
        }
        else
        {
            const fileName file
            (
                runTime.constant()/"triSurface"/keywords::get<fileName>(rd, "file")
            );
            // Closed and manifold, or a FatalIOError naming `file`
            surf.reset(new targetSurface(file, rd, "file"));
            // Not self-intersecting, shells apart and not nested
            surfaceCheck::check(*surf, rd, "file", surfaceCheck::disjointShells);
            rb = surf->bounds();
            const targetSurface& S = *surf;
            inside = [&S](const point& p) { return S.inside(p); };
        }

        // A sparse region: every stride-th lattice point along each
        // axis, at the lattice mass (density rho0/stride^d)
        const label stride = keywords::getOrDefault<label>(rd, "stride", 1);
        if (stride < 1)
        {
            FatalIOErrorInFunction(rd)
                << "stride must be >= 1 (every stride-th lattice point),"
                << " not " << stride << exit(FatalIOError);
        }

        FixedList<label, 3> lo, hi;
        for (direction d = 0; d < 3; ++d)
        {
            // Not clipped to the mesh: a region reaching outside it is
            // an error below, not silently cut
            // Clamped so that a huge lattice is counted, not overflowed
            lo[d] = label(max(ceil((rb.min()[d] - origin[d])/dx), -1e9));
            hi[d] = label(min(floor((rb.max()[d] - origin[d])/dx), 1e9));
            if (d == emptyDir) lo[d] = hi[d] = 0;
        }
        double nBox = 1;
        for (direction d = 0; d < 3; ++d)
        {
            nBox *= max(double(hi[d]) - lo[d] + 1, 0.0)/(d == emptyDir ? 1 : stride);
        }
        checkMemory(rd, e.keyword(), nBox);

        const scalar zMid =
            emptyDir >= 0 ? 0.5*(bb.min()[emptyDir] + bb.max()[emptyDir]) : 0;
        FixedList<label, 3> ijk;
        for (ijk[2] = lo[2]; ijk[2] <= hi[2]; ++ijk[2])
        for (ijk[1] = lo[1]; ijk[1] <= hi[1]; ++ijk[1])
        for (ijk[0] = lo[0]; ijk[0] <= hi[0]; ++ijk[0])
        {
            point p;
            for (direction d = 0; d < 3; ++d)
            {
                p[d] = d == emptyDir ? zMid : origin[d] + ijk[d]*dx;
            }
            // Test the region in the plane the user gave it (2D: the
            // region's own mid-plane is irrelevant)
            point pt = p;
            if (emptyDir >= 0) pt[emptyDir] = 0.5*(rb.min()[emptyDir] + rb.max()[emptyDir]);
            if
            (
                (ijk[0] - lo[0]) % stride || (ijk[1] - lo[1]) % stride
             || (ijk[2] - lo[2]) % stride
             || !inside(pt) || used.found(ijk)
            )
            {
                continue;
            }
            used.insert(ijk);
            if (jitter > 0)
            {
                p += project(jitter*dx*(rnd.sample01<vector>() - 0.5*vector::one))
                   - project(Zero);
            }
            s.x.append(p);
            s.U.append(U);
            s.m.append(mLattice);
        }
    }

    // Every particle must start inside the mesh
    for (label i = n0; i < s.x.size(); ++i)
    {
        if (mesh.cellTree().findInside(s.x[i]) < 0)
        {
            FatalIOErrorInFunction(rd)
                << "region " << e.keyword() << " seeds a particle at "
                << s.x[i] << " outside the mesh " << bb
                << exit(FatalIOError);
        }
    }
    Info<< "Region " << e.keyword() << " (" << type << "): "
        << s.x.size() - n0 << " particles" << endl;
    if (s.x.size() == n0)
    {
        WarningInFunction
            << "region " << e.keyword() << " seeds no particles" << endl;
    }
}
