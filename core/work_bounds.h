// Upper bounds on the numbers that multiply an operation's work, checked before the work starts
// and the same wherever the number is given (the case file, the command line, Python): beyond
// them a run takes hours or all the memory without telling the user anything a smaller number
// would not (the trim at 100,000 azimuths already took 25 s; 1e8 ran out of time and memory).
#pragma once

namespace rotorad {

// Harmonics of a trim or a periodic model: the seed's cases use 2; 20 resolves a 4-bladed
// rotor's 5/rev loads four times over.
inline constexpr int kMaxHarmonics = 20;
// Azimuths per revolution (trim, linearization, periodic quadrature): a point every 0.1 deg.
inline constexpr int kMaxAzimuthPoints = 3600;
// Uniform integration steps of a Floquet monodromy over one period: 28 per degree of azimuth,
// beyond the adaptive method's needs at any tolerance a double resolves.
inline constexpr int kMaxFloquetSteps = 100000;

}  // namespace rotorad
