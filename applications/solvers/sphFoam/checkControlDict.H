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
    The Time's own settings that it would use unchecked, checked before
    it reads them: it divides by writeInterval (0: SIGFPE; negative: a run
    that writes nothing), and a restart reads the positions back to
    writePrecision digits, so below 6 it starts from other positions (a
    column at 1 digit restarts strongly compressed). writePrecision in [6, 30].

\*---------------------------------------------------------------------------*/

{
    const fileName file(args.rootPath()/args.globalCaseName()/"system"/"controlDict");
    if (isFile(file))
    {
        inputScan::fpeHold hold;
        IFstream is(file);
        const dictionary d(is);
        const scalar interval = d.getOrDefault<scalar>("writeInterval", 1);
        if (!(interval > 0))
        {
            FatalIOErrorInFunction(d)
                << "writeInterval " << interval << " must be positive (seconds"
                << " or steps between writes, by writeControl)"
                << exit(FatalIOError);
        }
        const label precision = d.getOrDefault<label>("writePrecision", 6);
        if (precision < 6 || precision > 30)
        {
            FatalIOErrorInFunction(d)
                << "writePrecision " << precision << " is out of range [6, 30]:"
                << " a restart reads the positions back to that many digits"
                << exit(FatalIOError);
        }
    }
}
