#include "input/schema.hpp"

namespace trackdyn::input {

namespace {
// The shared builders of input/schema.hpp.
const auto num = number_key;
KeySpec stiff(std::string key, std::string def, std::string help) {
    KeySpec k =
        num(std::move(key), dim::stiffness, "N/m", std::move(def), 0, true, std::move(help));
    k.rigid_ok = true;
    return k;
}
const auto choice = choice_key;
KeySpec repeated(std::string key, std::string help) {
    KeySpec k;
    k.key = std::move(key);
    k.kind = Kind::Repeated;
    k.def.assign(1, '-'); // not = "-": GCC 12 -Wrestrict false positive (PR 105329)
    k.help = std::move(help);
    return k;
}
// `<layer>.model`, `.dynamic_stiffness`, `.dynamic_frequency`, `.loss_factor` of a layer that may
// be viscoelastic as the pad is (docs/theory.md): `noun` names it, `statics` its static keys.
void add_viscoelastic_keys(std::vector<KeySpec>& keys, const std::string& layer,
                           const std::string& noun, const std::string& statics) {
    keys.push_back(choice_key(
        layer + ".model", {"kelvin", "viscoelastic"}, "kelvin",
        noun + " model: `kelvin`, the spring " + statics + " and the dashpot " + layer +
            ".damping; `viscoelastic`, as pad.model = viscoelastic: the static spring in "
            "parallel with a standard linear solid's branch fitted to " +
            layer + ".dynamic_stiffness at " + layer + ".dynamic_frequency and, when given, " +
            layer +
            ".loss_factor there, or with several datasheet points a generalised Maxwell model "
            "of up to 3 branches fitted by least squares (docs/theory.md)"));
    {
        KeySpec k =
            number_key(layer + ".dynamic_stiffness", dim::stiffness, "N/m", "-", 0, true,
                       "datasheet dynamic stiffnesses |K| of the " + noun +
                           " per rail seat, one per " + layer + ".dynamic_frequency; " + layer +
                           ".model = viscoelastic only, and there required; each "
                           "must exceed the static stiffness (" +
                           statics + ")");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    {
        KeySpec k = number_key(layer + ".dynamic_frequency", dim::frequency, "Hz", "-", 0, true,
                               "frequencies of " + layer + ".dynamic_stiffness (and of " + layer +
                                   ".loss_factor), distinct; " + layer +
                                   ".model = viscoelastic only, and there required");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    {
        KeySpec k =
            number_key(layer + ".loss_factor", dim::none, "-", "-", 0, false,
                       "datasheet loss factors Im K / Re K of the " + noun + ", one per " + layer +
                           ".dynamic_frequency, which the fit reproduces; or "
                           "none (then the fit follows |K| alone); " +
                           layer + ".model = viscoelastic only");
        k.kind = Kind::List;
        k.hi = 2;
        keys.push_back(k);
    }
}
} // namespace

void add_track_keys(std::vector<KeySpec>& keys) {
    keys.push_back(choice("rail.preset", {"UIC60", "60E1", "UIC54", "54E1", "49E1", "136RE"},
                          "UIC60",
                          "rail profile: sets E, I, A, mass and W_foot (see docs/rails.md for "
                          "the values and their sources); any of them can be set explicitly"));
    keys.push_back(choice("rail.model", {"euler-bernoulli", "timoshenko"}, "euler-bernoulli",
                          "rail beam theory"));
    keys.push_back(num("rail.E", dim::pressure, "Pa", "preset", 0, true, "Young's modulus"));
    keys.push_back(num("rail.I", dim::second_moment, "m^4", "preset", 0, true,
                       "second moment of area (vertical bending)"));
    keys.push_back(num("rail.A", dim::area, "m^2", "preset", 0, true, "cross-section area"));
    keys.push_back(
        num("rail.mass", dim::mass_per_length, "kg/m", "preset", 0, true, "mass per length"));
    keys.push_back(num("rail.W_foot", dim::section_modulus, "m^3", "preset", 0, true,
                       "section modulus to the rail foot (foot stress = M / W_foot)"));
    keys.push_back(
        num("rail.G", dim::pressure, "Pa", "81GPa", 0, true, "shear modulus (Timoshenko rail)"));
    {
        KeySpec k = num("rail.kappa", dim::none, "-", "0.4", 0, true,
                        "shear coefficient (Timoshenko rail); about 0.4 for a rail in vertical "
                        "bending");
        k.hi = 1;
        keys.push_back(k);
    }
    keys.push_back(stiff("rail.seat_stiffness", "rigid",
                         "the rail's own compliance at a rail seat, in series with the pad "
                         "(the paper's rho_rail)"));
    keys.push_back(num("rail.damping_mass", dim::frequency, "1/s", "0", 0, false,
                       "Rayleigh damping of the rail, C = a M + b K: a"));
    keys.push_back(num("rail.damping_stiffness", dim::time, "s", "0", 0, false,
                       "Rayleigh damping of the rail: b"));

    keys.push_back(preset_key("pad", "rail pad"));
    keys.push_back(stiff("pad.stiffness", "", "rail pad stiffness per rail seat"));
    keys.push_back(num("pad.damping", dim::damping, "N s/m", "75kN*s/m", 0, false,
                       "rail pad damping per rail seat; default: 75 kN s/m, a ballasted track's "
                       "pad (Zhai, Vehicle-Track Coupled Dynamics, 2020, table 2.4)"));
    keys.push_back(choice("pad.model", {"kelvin", "viscoelastic", "nonlinear"}, "kelvin",
                          "rail pad model: `kelvin`, the spring pad.stiffness and the dashpot "
                          "pad.damping; `viscoelastic`, a standard linear solid (the static "
                          "spring pad.stiffness in parallel with a spring and dashpot in series) "
                          "fitted to pad.dynamic_stiffness at pad.dynamic_frequency and, when "
                          "given, pad.loss_factor there; with several datasheet points a "
                          "generalised Maxwell model of up to 3 branches fitted by least squares "
                          "(docs/theory.md); `nonlinear`, the load-deflection curve pad.curve "
                          "preloaded by pad.clamping_force, with the dashpot pad.damping (static "
                          "and receptance only)"));
    {
        KeySpec k = num("pad.dynamic_stiffness", dim::stiffness, "N/m", "-", 0, true,
                        "datasheet dynamic stiffnesses |K| of the pad per rail seat, one per "
                        "pad.dynamic_frequency (EN 13146-9); pad.model = viscoelastic only, and "
                        "there required; each must exceed pad.stiffness. One point: a standard "
                        "linear solid; several: a generalised Maxwell model fitted by least "
                        "squares (docs/theory.md)");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    {
        KeySpec k = num("pad.dynamic_frequency", dim::frequency, "Hz", "-", 0, true,
                        "frequencies of pad.dynamic_stiffness (and of pad.loss_factor), distinct; "
                        "pad.model = viscoelastic only, and there required");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    {
        KeySpec k;
        k.key = "pad.curve";
        k.kind = Kind::Text;
        k.def.assign(1, '-');
        k.help = "load-deflection curve of the pad per rail seat, `F:d, F:d, ...`: compression "
                 "force and compression pairs with units (`0kN:0mm, 20kN:0.35mm, 70kN:0.9mm`), "
                 "the first 0:0, both rising; interpolated by a monotone cubic, continued with "
                 "its end slope beyond the last point; pad.model = nonlinear only, and there "
                 "required (docs/theory.md)";
        keys.push_back(k);
    }
    keys.push_back(num("pad.clamping_force", dim::force, "N", "-", 0, false,
                       "the fastening's clamping (toe) force on the pad per rail seat. With "
                       "pad.model = nonlinear it preloads the curve, and is required there (0: "
                       "an unclamped pad); with a linear pad it is the tension a rail seat takes "
                       "before it opens, the threshold of the pad-tension warning beside the "
                       "rail's dead load (unset: the dead load alone)"));
    {
        KeySpec k = num("pad.secant_loads", dim::force, "N", "-", 0, false,
                        "two rail-seat loads F1, F2 between which `trackdyn static` reports the "
                        "curve's secant stiffness (F2 - F1) / (d2 - d1), as a datasheet states it "
                        "(EN 13146-9); pad.model = nonlinear only");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    keys.push_back(num("pad.zone", dim::length, "m", "auto", 0, true,
                       "half-width of the zone around each wheel where a Newmark or HHT run "
                       "applies the nonlinear pad law; beyond it each pad is linear with its "
                       "tangent stiffness, and the run reports the largest force that leaves out "
                       "(docs/dynamics.md); auto: 2 pi / beta; pad.model = nonlinear only"));

    keys.push_back(preset_key("sleeper", "sleeper"));
    keys.push_back(num("sleeper.spacing", dim::length, "m", "", 0, true, "sleeper spacing"));
    keys.push_back(num("sleeper.mass", dim::mass, "kg", "145kg", 0, true,
                       "sleeper mass per rail seat (half the sleeper); default: half a B70 "
                       "monoblock (290 kg)"));
    keys.push_back(stiff("sleeper.stiffness", "rigid",
                         "the sleeper's own compliance, in series with the ballast (the paper's "
                         "rho_sleeper)"));
    keys.push_back(num("sleeper.bearing_area", dim::area, "m^2", "0.39m^2", 0, true,
                       "sleeper bearing area on the ballast per rail seat (ballast pressure = "
                       "ballast force / area); default: half the soffit of a B70, 2.6 m x 0.30 m"));

    keys.push_back(num("usp.stiffness", dim::stiffness, "N/m", "-", 0, true,
                       "under-sleeper pad stiffness per rail seat, a layer between the sleeper "
                       "and the ballast; unset (and no usp.bedding_modulus): no under-sleeper "
                       "pad. Give this or usp.bedding_modulus, not both"));
    keys.push_back(num("usp.bedding_modulus", dim::bedding_modulus, "N/mm^3", "-", 0, true,
                       "under-sleeper pad bedding modulus (EN 16730: pressure over deflection); "
                       "the layer's stiffness per rail seat is this times sleeper.bearing_area. "
                       "Give this or usp.stiffness, not both"));
    keys.push_back(num("usp.damping", dim::damping, "N s/m", "0", 0, false,
                       "under-sleeper pad damping per rail seat, a dashpot beside the pad's "
                       "spring; needs the pad (usp.stiffness or usp.bedding_modulus)"));
    add_viscoelastic_keys(keys, "usp", "under-sleeper pad", "usp.stiffness or usp.bedding_modulus");

    keys.push_back(stiff("ballast.stiffness", "", "ballast stiffness per rail seat"));
    keys.push_back(num("ballast.damping", dim::damping, "N s/m", "58.8kN*s/m", 0, false,
                       "ballast damping per rail seat; default: 58.8 kN s/m (Zhai, 2020, "
                       "table 2.4)"));
    keys.push_back(num("ballast.mass", dim::mass, "kg", "0", 0, false,
                       "vibrating ballast mass per rail seat (Zhai); 0: no ballast node, "
                       "ballast and subgrade act as one layer"));
    keys.push_back(num("ballast.shear_stiffness", dim::stiffness, "N/m", "0", 0, false,
                       "shear coupling between neighbouring ballast masses (needs ballast.mass)"));
    keys.push_back(num("ballast.shear_damping", dim::damping, "N s/m", "0", 0, false,
                       "shear damping between neighbouring ballast masses"));

    keys.push_back(num("mat.stiffness", dim::stiffness, "N/m", "-", 0, true,
                       "ballast mat stiffness per rail seat, a layer between the ballast (or the "
                       "ballast mass) and the subgrade; unset: no ballast mat"));
    keys.push_back(num("mat.damping", dim::damping, "N s/m", "0", 0, false,
                       "ballast mat damping per rail seat, a dashpot beside the mat's spring; "
                       "needs mat.stiffness"));
    add_viscoelastic_keys(keys, "mat", "ballast mat", "mat.stiffness");

    keys.push_back(stiff("subgrade.stiffness", "rigid", "subgrade stiffness per rail seat"));
    keys.push_back(
        num("subgrade.damping", dim::damping, "N s/m", "31.15kN*s/m", 0, false,
            "subgrade damping per rail seat; default: 31.15 kN s/m (Zhai, 2020, table 2.4)"));

    {
        KeySpec k = num("track.sleepers", dim::none, "-", "auto", 2, false,
                        "number of sleepers; `auto`: enough for the loads plus 3 pi / beta of "
                        "track beyond them on each side");
        k.kind = Kind::Integer;
        keys.push_back(k);
    }
    {
        KeySpec k = num("track.elements_per_bay", dim::none, "-", "4", 1, false,
                        "rail elements between two sleepers (even: midspan is a node)");
        k.kind = Kind::Integer;
        k.hi = 64;
        keys.push_back(k);
    }
    {
        KeySpec k = num("track.max_sleepers", dim::none, "-", "100000", 2, false,
                        "a budget: refuse a model with more sleepers than this (given by "
                        "track.sleepers, or needed by `auto` for the positions, run length or "
                        "absorbing length) before building it; 100000 sleepers are 60 km of "
                        "track at 0.6 m");
        k.kind = Kind::Integer;
        k.hi = 1e9;
        keys.push_back(k);
    }
    keys.push_back(choice("track.foundation", {"discrete", "continuous", "slab"}, "discrete",
                          "discrete sleeper supports, a continuous Winkler foundation "
                          "(verification against Hetenyi), or a slab track: the rail on its "
                          "pads at sleeper.spacing on a continuous concrete slab ([slab] keys; "
                          "no sleeper mass, ballast, USP or mat)"));
    keys.push_back(num("track.foundation_modulus", dim::modulus_per_length, "N/m^2", "smeared", 0,
                       true,
                       "continuous foundation modulus; `smeared`: the support stack's series "
                       "stiffness / spacing (Zimmermann)"));
    keys.push_back(num("track.foundation_damping", dim::damping_per_length, "N s/m^2", "0", 0,
                       false, "continuous foundation damping"));
    keys.push_back(repeated(
        "track.override",
        "per-sleeper change, repeatable: `SLEEPERS: KEY = VALUE`, SLEEPERS an index from 0 at "
        "the left end, a range `A..B`, or relative to the centre sleeper: `c`, `c+3`, "
        "`c-5..c+5`; KEY one of pad.stiffness, pad.damping, sleeper.mass, ballast.stiffness, "
        "ballast.damping, ballast.mass, subgrade.stiffness, subgrade.damping, usp.stiffness, "
        "usp.bedding_modulus, usp.damping, mat.stiffness, mat.damping (a USP or mat stiffness "
        "where the case has none adds the layer on those sleepers; a viscoelastic layer's "
        "branches scale with its static stiffness)"));
    keys.push_back(repeated("track.ramp",
                            "linear transition, repeatable: `A..B: KEY = V1 -> V2` sets KEY from "
                            "V1 at sleeper A to V2 at sleeper B (applied after the overrides)"));
    keys.push_back(num("slab.width", dim::length, "m", "-", 0, true,
                       "width of slab carried by one rail (half the slab of a track); "
                       "track.foundation = slab only, and there required"));
    keys.push_back(num("slab.thickness", dim::length, "m", "-", 0, true,
                       "slab thickness; with slab.width and slab.youngs_modulus the bending "
                       "stiffness per rail E b h^3 / 12 (uncracked, no composite action with the "
                       "layer beneath); track.foundation = slab only, and there required"));
    keys.push_back(num("slab.youngs_modulus", dim::pressure, "Pa", "-", 0, true,
                       "Young's modulus of the slab's concrete; track.foundation = slab only, "
                       "and there required"));
    keys.push_back(num("slab.mass", dim::mass_per_length, "kg/m", "auto", 0, false,
                       "slab mass per length for one rail; `auto`: 2500 kg/m^3 (reinforced "
                       "concrete, EN 1991-1-1 table A.1) times slab.width times slab.thickness"));
    keys.push_back(num("slab.foundation_modulus", dim::modulus_per_length, "N/m^2", "-", 0, true,
                       "Winkler modulus of the slab's support (hydraulically bonded layer, frost "
                       "protection layer and subgrade together) per length of slab for one rail: "
                       "the modulus of subgrade reaction [N/m^3] times slab.width; "
                       "track.foundation = slab only, and there required"));
    keys.push_back(num("slab.foundation_damping", dim::damping_per_length, "N s/m^2", "0", 0, false,
                       "viscous damping of the slab's foundation per length of slab for one "
                       "rail"));
}

void add_static_keys(std::vector<KeySpec>& keys) {
    {
        KeySpec k = num("static.wheel_loads", dim::force, "N", "", 0, true,
                        "wheel loads (comma-separated), positive downward");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    {
        KeySpec k = num("static.positions", dim::length, "m", "0", -1e9, false,
                        "load positions measured from the centre sleeper (0: over it, "
                        "spacing/2: midspan), one per wheel load");
        k.kind = Kind::List;
        keys.push_back(k);
    }
    keys.push_back(num("static.cant_deficiency", dim::length, "m", "0", 0, false,
                       "cant deficiency alpha for the semi-static load (Giannakos 2022, eq. 5-1)"));
    keys.push_back(num("static.cg_height", dim::length, "m", "1.8", 0, true,
                       "height of the vehicle's centre of gravity above the rail head (eq. 5-1)"));
    keys.push_back(num("static.contact_distance", dim::length, "m", "1.5", 0, true,
                       "distance between the wheel contact points, e of eq. (5-1)"));
}

} // namespace trackdyn::input
