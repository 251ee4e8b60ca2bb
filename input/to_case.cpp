// CaseValues -> Case: one binding per schema key (the table in bindings()), then the checks that
// need several keys. docs/architecture.md, "the typed case".
#include "input/case.hpp"

#include "input/rails.hpp"
#include "input/schema.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace trackdyn::input {

namespace {

// ---- the enums' words, in the schema's order ----------------------------------------------------

template <class E, std::size_t N> struct Words { std::array<std::string_view, N> w; };
constexpr Words<RailModel, 2> rail_model{{"euler-bernoulli", "timoshenko"}};
constexpr Words<PadModel, 3> pad_model{{"kelvin", "viscoelastic", "nonlinear"}};
constexpr Words<LayerModel, 2> layer_model{{"kelvin", "viscoelastic"}};
constexpr Words<Foundation, 3> foundation{{"discrete", "continuous", "slab"}};
constexpr Words<VehicleModel, 4> vehicle_model{{"force", "unsprung", "quarter", "halfcar"}};
constexpr Words<ContactLawKind, 2> contact_law{{"hertz", "linear"}};
constexpr Words<DefectType, 4> defect_type{{"none", "cosine", "corrugation", "joint"}};
constexpr Words<SolverMethod, 3> solver_method{{"newmark", "hht", "ida"}};
constexpr Words<OnOff, 2> on_off{{"off", "on"}};
constexpr Words<HTrackFrom, 2> h_track_from{{"fe", "zimmermann"}};
constexpr Words<DynamicSource, 3> dynamic_source{{"single-mass", "full-model", "psd"}};
constexpr Words<TrackQuality, 3> track_quality{{"very-good", "good", "poor"}};
constexpr Words<CompareVary, 2> compare_vary{{"speed", "wavelength"}};
constexpr Words<ProfileKind, 2> profile_kind{{"level", "versine"}};
constexpr Words<ProfileSign, 2> profile_sign{{"down", "up"}};
constexpr Words<ProfileGaps, 2> profile_gaps{{"refuse", "bridge"}};
constexpr Words<ProfileEnds, 2> profile_ends{{"refuse", "taper"}};
constexpr Words<PaperReference, 2> paper_reference{{"none", "giannakos-2022"}};

template <class E, std::size_t N> std::string_view word(const Words<E, N>& t, E v) {
    return t.w.at(static_cast<std::size_t>(v));
}

constexpr auto words_of(RailModel) {
    return rail_model;
}
constexpr auto words_of(PadModel) {
    return pad_model;
}
constexpr auto words_of(LayerModel) {
    return layer_model;
}
constexpr auto words_of(Foundation) {
    return foundation;
}
constexpr auto words_of(VehicleModel) {
    return vehicle_model;
}
constexpr auto words_of(ContactLawKind) {
    return contact_law;
}
constexpr auto words_of(DefectType) {
    return defect_type;
}
constexpr auto words_of(SolverMethod) {
    return solver_method;
}
constexpr auto words_of(OnOff) {
    return on_off;
}
constexpr auto words_of(HTrackFrom) {
    return h_track_from;
}
constexpr auto words_of(DynamicSource) {
    return dynamic_source;
}
constexpr auto words_of(TrackQuality) {
    return track_quality;
}
constexpr auto words_of(CompareVary) {
    return compare_vary;
}
constexpr auto words_of(ProfileKind) {
    return profile_kind;
}
constexpr auto words_of(ProfileSign) {
    return profile_sign;
}
constexpr auto words_of(ProfileGaps) {
    return profile_gaps;
}
constexpr auto words_of(ProfileEnds) {
    return profile_ends;
}
constexpr auto words_of(PaperReference) {
    return paper_reference;
}

// ---- field counts of the section structs (aggregates), for the one-field-per-key test ---------

struct AnyField {
    template <class T> operator T() const { return T{}; } // only counts fields
};
template <class T, class... A> constexpr std::size_t field_count() {
    if constexpr (requires { T{A{}..., AnyField{}}; })
        return field_count<T, A..., AnyField>();
    else
        return sizeof...(A);
}

// ---- reading one key into its field ------------------------------------------------------------

struct Reader {
    const CaseValues& cv;
    Case& c;
    std::vector<std::string>& errors;

    void read(const std::string& key, double& f) {
        if (auto v = cv.number_opt(key)) {
            f = *v;
        } else {
            // Not given: a required key is missing; a `preset` default is resolved later.
            f = std::numeric_limits<double>::quiet_NaN();
            if (find_key(key)->def.empty()) c.missing.push_back(key);
        }
    }
    void read(const std::string& key, std::optional<double>& f) { f = cv.number_opt(key); }
    void read(const std::string& key, std::vector<double>& f) { f = cv.list(key); }
    void read(const std::string& key, long& f) { f = cv.integer_opt(key).value_or(0); }
    void read(const std::string& key, std::optional<long>& f) { f = cv.integer_opt(key); }
    void read(const std::string& key, std::string& f) { f = cv.text(key); }
    template <class E>
    requires std::is_enum_v<E>
    void read(const std::string& key, E& f) {
        const std::string t = cv.text(key);
        const auto w = words_of(E{}).w;
        for (std::size_t i = 0; i < w.size(); ++i)
            if (w[i] == t) {
                f = static_cast<E>(i);
                return;
            }
        // The schema's choices and the enum's words disagree: a programming error.
        throw std::logic_error("to_case: '" + t + "' of " + key + " has no enum value");
    }
    void read(const std::string& key, std::vector<SleeperChange>& f);
    void read(const std::string& key, std::vector<DesignOption>& f);
};

struct Binding {
    std::string key, section;
    std::size_t fields;
    std::function<void(Reader&)> read;
};

template <class S, class T>
Binding bind(const char* key, const char* section, S Case::*sec, T S::*field) {
    return {key, section, field_count<S>(),
            [=, k = std::string(key)](Reader& r) { r.read(k, r.c.*sec.*field); }};
}

const std::vector<Binding>& bindings() {
    static const std::vector<Binding> b = [] {
        std::vector<Binding> v;
        auto add = [&](Binding x) { v.push_back(std::move(x)); };
        add(bind("rail.preset", "rail", &Case::rail, &RailKeys::preset));
        add(bind("rail.model", "rail", &Case::rail, &RailKeys::model));
        add(bind("rail.E", "rail", &Case::rail, &RailKeys::E));
        add(bind("rail.I", "rail", &Case::rail, &RailKeys::I));
        add(bind("rail.A", "rail", &Case::rail, &RailKeys::A));
        add(bind("rail.mass", "rail", &Case::rail, &RailKeys::mass));
        add(bind("rail.W_foot", "rail", &Case::rail, &RailKeys::W_foot));
        add(bind("rail.G", "rail", &Case::rail, &RailKeys::G));
        add(bind("rail.kappa", "rail", &Case::rail, &RailKeys::kappa));
        add(bind("rail.seat_stiffness", "rail", &Case::rail, &RailKeys::seat_stiffness));
        add(bind("rail.damping_mass", "rail", &Case::rail, &RailKeys::damping_mass));
        add(bind("rail.damping_stiffness", "rail", &Case::rail, &RailKeys::damping_stiffness));
        add(bind("rail.loss_factor", "rail", &Case::rail, &RailKeys::loss_factor));
        add(bind("pad.preset", "pad", &Case::pad, &PadKeys::preset));
        add(bind("pad.stiffness", "pad", &Case::pad, &PadKeys::stiffness));
        add(bind("pad.damping", "pad", &Case::pad, &PadKeys::damping));
        add(bind("pad.loss_factor", "pad", &Case::pad, &PadKeys::loss_factor));
        add(bind("pad.model", "pad", &Case::pad, &PadKeys::model));
        add(bind("pad.dynamic_stiffness", "pad", &Case::pad, &PadKeys::dynamic_stiffness));
        add(bind("pad.dynamic_frequency", "pad", &Case::pad, &PadKeys::dynamic_frequency));
        add(bind("pad.curve", "pad", &Case::pad, &PadKeys::curve));
        add(bind("pad.clamping_force", "pad", &Case::pad, &PadKeys::clamping_force));
        add(bind("pad.secant_loads", "pad", &Case::pad, &PadKeys::secant_loads));
        add(bind("pad.zone", "pad", &Case::pad, &PadKeys::zone));
        add(bind("sleeper.preset", "sleeper", &Case::sleeper, &SleeperKeys::preset));
        add(bind("sleeper.spacing", "sleeper", &Case::sleeper, &SleeperKeys::spacing));
        add(bind("sleeper.mass", "sleeper", &Case::sleeper, &SleeperKeys::mass));
        add(bind("sleeper.stiffness", "sleeper", &Case::sleeper, &SleeperKeys::stiffness));
        add(bind("sleeper.bearing_area", "sleeper", &Case::sleeper, &SleeperKeys::bearing_area));
        add(bind("usp.stiffness", "usp", &Case::usp, &UspKeys::stiffness));
        add(bind("usp.bedding_modulus", "usp", &Case::usp, &UspKeys::bedding_modulus));
        add(bind("usp.damping", "usp", &Case::usp, &UspKeys::damping));
        add(bind("usp.model", "usp", &Case::usp, &UspKeys::model));
        add(bind("usp.dynamic_stiffness", "usp", &Case::usp, &UspKeys::dynamic_stiffness));
        add(bind("usp.dynamic_frequency", "usp", &Case::usp, &UspKeys::dynamic_frequency));
        add(bind("usp.loss_factor", "usp", &Case::usp, &UspKeys::loss_factor));
        add(bind("ballast.stiffness", "ballast", &Case::ballast, &BallastKeys::stiffness));
        add(bind("ballast.damping", "ballast", &Case::ballast, &BallastKeys::damping));
        add(bind("ballast.loss_factor", "ballast", &Case::ballast, &BallastKeys::loss_factor));
        add(bind("ballast.mass", "ballast", &Case::ballast, &BallastKeys::mass));
        add(bind("ballast.shear_stiffness", "ballast", &Case::ballast,
                 &BallastKeys::shear_stiffness));
        add(bind("ballast.shear_damping", "ballast", &Case::ballast, &BallastKeys::shear_damping));
        add(bind("mat.stiffness", "mat", &Case::mat, &MatKeys::stiffness));
        add(bind("mat.damping", "mat", &Case::mat, &MatKeys::damping));
        add(bind("mat.model", "mat", &Case::mat, &MatKeys::model));
        add(bind("mat.dynamic_stiffness", "mat", &Case::mat, &MatKeys::dynamic_stiffness));
        add(bind("mat.dynamic_frequency", "mat", &Case::mat, &MatKeys::dynamic_frequency));
        add(bind("mat.loss_factor", "mat", &Case::mat, &MatKeys::loss_factor));
        add(bind("subgrade.stiffness", "subgrade", &Case::subgrade, &SubgradeKeys::stiffness));
        add(bind("subgrade.damping", "subgrade", &Case::subgrade, &SubgradeKeys::damping));
        add(bind("subgrade.loss_factor", "subgrade", &Case::subgrade, &SubgradeKeys::loss_factor));
        add(bind("track.sleepers", "track", &Case::track, &TrackKeys::sleepers));
        add(bind("track.elements_per_bay", "track", &Case::track, &TrackKeys::elements_per_bay));
        add(bind("track.max_sleepers", "track", &Case::track, &TrackKeys::max_sleepers));
        add(bind("track.foundation", "track", &Case::track, &TrackKeys::foundation));
        add(bind("track.foundation_modulus", "track", &Case::track,
                 &TrackKeys::foundation_modulus));
        add(bind("track.foundation_damping", "track", &Case::track,
                 &TrackKeys::foundation_damping));
        add(bind("track.override", "track", &Case::track, &TrackKeys::override_));
        add(bind("track.ramp", "track", &Case::track, &TrackKeys::ramp));
        add(bind("slab.width", "slab", &Case::slab, &SlabKeys::width));
        add(bind("slab.thickness", "slab", &Case::slab, &SlabKeys::thickness));
        add(bind("slab.youngs_modulus", "slab", &Case::slab, &SlabKeys::youngs_modulus));
        add(bind("slab.mass", "slab", &Case::slab, &SlabKeys::mass));
        add(bind("slab.foundation_modulus", "slab", &Case::slab, &SlabKeys::foundation_modulus));
        add(bind("slab.foundation_damping", "slab", &Case::slab, &SlabKeys::foundation_damping));
        add(bind("static.wheel_loads", "static", &Case::static_, &StaticKeys::wheel_loads));
        add(bind("static.positions", "static", &Case::static_, &StaticKeys::positions));
        add(bind("static.cant_deficiency", "static", &Case::static_, &StaticKeys::cant_deficiency));
        add(bind("static.cg_height", "static", &Case::static_, &StaticKeys::cg_height));
        add(bind("static.contact_distance", "static", &Case::static_,
                 &StaticKeys::contact_distance));
        add(bind("vehicle.preset", "vehicle", &Case::vehicle, &VehicleKeys::preset));
        add(bind("vehicle.model", "vehicle", &Case::vehicle, &VehicleKeys::model));
        add(bind("vehicle.speed", "vehicle", &Case::vehicle, &VehicleKeys::speed));
        add(bind("vehicle.wheel_load", "vehicle", &Case::vehicle, &VehicleKeys::wheel_load));
        add(bind("vehicle.unsprung_mass", "vehicle", &Case::vehicle, &VehicleKeys::unsprung_mass));
        add(bind("vehicle.sprung_mass", "vehicle", &Case::vehicle, &VehicleKeys::sprung_mass));
        add(bind("vehicle.primary_stiffness", "vehicle", &Case::vehicle,
                 &VehicleKeys::primary_stiffness));
        add(bind("vehicle.primary_damping", "vehicle", &Case::vehicle,
                 &VehicleKeys::primary_damping));
        add(bind("vehicle.body_mass", "vehicle", &Case::vehicle, &VehicleKeys::body_mass));
        add(bind("vehicle.body_pitch_inertia", "vehicle", &Case::vehicle,
                 &VehicleKeys::body_pitch_inertia));
        add(bind("vehicle.bogie_mass", "vehicle", &Case::vehicle, &VehicleKeys::bogie_mass));
        add(bind("vehicle.bogie_pitch_inertia", "vehicle", &Case::vehicle,
                 &VehicleKeys::bogie_pitch_inertia));
        add(bind("vehicle.secondary_stiffness", "vehicle", &Case::vehicle,
                 &VehicleKeys::secondary_stiffness));
        add(bind("vehicle.secondary_damping", "vehicle", &Case::vehicle,
                 &VehicleKeys::secondary_damping));
        add(bind("vehicle.bogie_distance", "vehicle", &Case::vehicle,
                 &VehicleKeys::bogie_distance));
        add(bind("vehicle.wheelbase", "vehicle", &Case::vehicle, &VehicleKeys::wheelbase));
        add(bind("vehicle.count", "vehicle", &Case::vehicle, &VehicleKeys::count));
        add(bind("vehicle.gap", "vehicle", &Case::vehicle, &VehicleKeys::gap));
        add(bind("contact.law", "contact", &Case::contact, &ContactKeys::law));
        add(bind("contact.hertz_constant", "contact", &Case::contact,
                 &ContactKeys::hertz_constant));
        add(bind("contact.linear_stiffness", "contact", &Case::contact,
                 &ContactKeys::linear_stiffness));
        add(bind("defect.type", "defect", &Case::defect, &DefectKeys::type));
        add(bind("defect.position", "defect", &Case::defect, &DefectKeys::position));
        add(bind("defect.wavelength", "defect", &Case::defect, &DefectKeys::wavelength));
        add(bind("defect.depth", "defect", &Case::defect, &DefectKeys::depth));
        add(bind("defect.amplitude", "defect", &Case::defect, &DefectKeys::amplitude));
        add(bind("defect.length", "defect", &Case::defect, &DefectKeys::length));
        add(bind("defect.angle", "defect", &Case::defect, &DefectKeys::angle));
        add(bind("defect.ramp", "defect", &Case::defect, &DefectKeys::ramp));
        add(bind("profile.file", "profile", &Case::profile, &ProfileKeys::file));
        add(bind("profile.kind", "profile", &Case::profile, &ProfileKeys::kind));
        add(bind("profile.channel", "profile", &Case::profile, &ProfileKeys::channel));
        add(bind("profile.x_unit", "profile", &Case::profile, &ProfileKeys::x_unit));
        add(bind("profile.z_unit", "profile", &Case::profile, &ProfileKeys::z_unit));
        add(bind("profile.sign", "profile", &Case::profile, &ProfileKeys::sign));
        add(bind("profile.gaps", "profile", &Case::profile, &ProfileKeys::gaps));
        add(bind("profile.offset", "profile", &Case::profile, &ProfileKeys::offset));
        add(bind("profile.from", "profile", &Case::profile, &ProfileKeys::from));
        add(bind("profile.to", "profile", &Case::profile, &ProfileKeys::to));
        add(bind("profile.ends", "profile", &Case::profile, &ProfileKeys::ends));
        add(bind("profile.taper", "profile", &Case::profile, &ProfileKeys::taper));
        add(bind("profile.chord", "profile", &Case::profile, &ProfileKeys::chord));
        add(bind("profile.chord_behind", "profile", &Case::profile, &ProfileKeys::chord_behind));
        add(bind("profile.chord_ahead", "profile", &Case::profile, &ProfileKeys::chord_ahead));
        add(bind("profile.gain_min", "profile", &Case::profile, &ProfileKeys::gain_min));
        add(bind("run.before", "run", &Case::run, &RunKeys::before));
        add(bind("run.after", "run", &Case::run, &RunKeys::after));
        add(bind("solver.method", "solver", &Case::solver, &SolverKeys::method));
        add(bind("solver.dt", "solver", &Case::solver, &SolverKeys::dt));
        add(bind("solver.gamma", "solver", &Case::solver, &SolverKeys::gamma));
        add(bind("solver.beta", "solver", &Case::solver, &SolverKeys::beta));
        add(bind("solver.alpha", "solver", &Case::solver, &SolverKeys::alpha));
        add(bind("solver.rtol", "solver", &Case::solver, &SolverKeys::rtol));
        add(bind("solver.atol", "solver", &Case::solver, &SolverKeys::atol));
        add(bind("solver.max_steps", "solver", &Case::solver, &SolverKeys::max_steps));
        add(bind("solver.step_budget", "solver", &Case::solver, &SolverKeys::step_budget));
        add(bind("solver.window", "solver", &Case::solver, &SolverKeys::window));
        add(bind("solver.window_ahead", "solver", &Case::solver, &SolverKeys::window_ahead));
        add(bind("solver.window_behind", "solver", &Case::solver, &SolverKeys::window_behind));
        add(bind("output.every", "output", &Case::output, &OutputKeys::every));
        add(bind("output.sections", "output", &Case::output, &OutputKeys::sections));
        add(bind("output.sleepers", "output", &Case::output, &OutputKeys::sleepers));
        add(bind("irregularity.spectrum", "irregularity", &Case::irregularity,
                 &IrregularityKeys::spectrum));
        add(bind("irregularity.seed", "irregularity", &Case::irregularity,
                 &IrregularityKeys::seed));
        add(bind("irregularity.band_min", "irregularity", &Case::irregularity,
                 &IrregularityKeys::band_min));
        add(bind("irregularity.band_max", "irregularity", &Case::irregularity,
                 &IrregularityKeys::band_max));
        add(bind("irregularity.step", "irregularity", &Case::irregularity,
                 &IrregularityKeys::step));
        add(bind("irregularity.scale", "irregularity", &Case::irregularity,
                 &IrregularityKeys::scale));
        add(bind("sdof.m_nsm", "sdof", &Case::sdof, &SdofKeys::m_nsm));
        add(bind("sdof.m_track", "sdof", &Case::sdof, &SdofKeys::m_track));
        add(bind("sdof.h_track", "sdof", &Case::sdof, &SdofKeys::h_track));
        add(bind("sdof.h_track_from", "sdof", &Case::sdof, &SdofKeys::h_track_from));
        add(bind("sdof.damping_ratio", "sdof", &Case::sdof, &SdofKeys::damping_ratio));
        add(bind("sdof.wheel_load", "sdof", &Case::sdof, &SdofKeys::wheel_load));
        add(bind("sdof.ratios", "sdof", &Case::sdof, &SdofKeys::ratios));
        add(bind("sdof.wavelengths", "sdof", &Case::sdof, &SdofKeys::wavelengths));
        add(bind("sdof.speed", "sdof", &Case::sdof, &SdofKeys::speed));
        add(bind("sdof.example_ratio", "sdof", &Case::sdof, &SdofKeys::example_ratio));
        add(bind("sdof.example_mu", "sdof", &Case::sdof, &SdofKeys::example_mu));
        add(bind("sdof.defect_depth", "sdof", &Case::sdof, &SdofKeys::defect_depth));
        add(bind("design.dynamic_source", "design", &Case::design, &DesignKeys::dynamic_source));
        add(bind("design.speed", "design", &Case::design, &DesignKeys::speed));
        add(bind("design.defect_depth", "design", &Case::design, &DesignKeys::defect_depth));
        add(bind("design.defect_wavelength", "design", &Case::design,
                 &DesignKeys::defect_wavelength));
        add(bind("design.sprung_factor", "design", &Case::design, &DesignKeys::sprung_factor));
        add(bind("design.t", "design", &Case::design, &DesignKeys::t));
        add(bind("design.t_check", "design", &Case::design, &DesignKeys::t_check));
        add(bind("design.track_quality", "design", &Case::design, &DesignKeys::track_quality));
        add(bind("design.wheel_diameter", "design", &Case::design, &DesignKeys::wheel_diameter));
        add(bind("design.limit_seat_load", "design", &Case::design, &DesignKeys::limit_seat_load));
        add(bind("design.limit_ballast_pressure", "design", &Case::design,
                 &DesignKeys::limit_ballast_pressure));
        add(bind("design.limit_foot_stress", "design", &Case::design,
                 &DesignKeys::limit_foot_stress));
        add(bind("design.limit_deflection", "design", &Case::design,
                 &DesignKeys::limit_deflection));
        add(bind("design.pads", "design", &Case::design, &DesignKeys::pads));
        add(bind("design.pads_dynamic", "design", &Case::design, &DesignKeys::pads_dynamic));
        add(bind("design.option", "design", &Case::design, &DesignKeys::option));
        add(bind("compare.ratios", "compare", &Case::compare, &CompareKeys::ratios));
        add(bind("compare.vary", "compare", &Case::compare, &CompareKeys::vary));
        add(bind("compare.tolerance", "compare", &Case::compare, &CompareKeys::tolerance));
        add(bind("receptance.f_min", "receptance", &Case::receptance, &ReceptanceKeys::f_min));
        add(bind("receptance.f_max", "receptance", &Case::receptance, &ReceptanceKeys::f_max));
        add(bind("receptance.points_per_decade", "receptance", &Case::receptance,
                 &ReceptanceKeys::points_per_decade));
        add(bind("receptance.step", "receptance", &Case::receptance, &ReceptanceKeys::step));
        add(bind("receptance.elements_per_wavelength", "receptance", &Case::receptance,
                 &ReceptanceKeys::elements_per_wavelength));
        add(bind("receptance.absorbing_length", "receptance", &Case::receptance,
                 &ReceptanceKeys::absorbing_length));
        add(bind("receptance.absorbing_loss_factor", "receptance", &Case::receptance,
                 &ReceptanceKeys::absorbing_loss_factor));
        add(bind("receptance.decay_distances", "receptance", &Case::receptance,
                 &ReceptanceKeys::decay_distances));
        add(bind("receptance.pads", "receptance", &Case::receptance, &ReceptanceKeys::pads));
        add(bind("receptance.wheel_loads", "receptance", &Case::receptance,
                 &ReceptanceKeys::wheel_loads));
        add(bind("receptance.wheel_positions", "receptance", &Case::receptance,
                 &ReceptanceKeys::wheel_positions));
        add(bind("paper.reference", "paper", &Case::paper, &PaperKeys::reference));
        add(bind("paper.printed_values", "paper", &Case::paper, &PaperKeys::printed_values));
        add(bind("paper.pad_range", "paper", &Case::paper, &PaperKeys::pad_range));
        add(bind("paper.chord_length", "paper", &Case::paper, &PaperKeys::chord_length));
        return v;
    }();
    return b;
}

// ---- per-sleeper changes ----------------------------------------------------------------------

std::string trim(std::string s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// "12", "c", "c+3", "c-2" -> a sleeper reference.
SleeperRef sleeper_ref(const std::string& t, const std::string& where) {
    std::string s = trim(t);
    SleeperRef r;
    if (!s.empty() && s[0] == 'c') {
        r.from_centre = true;
        s = s.substr(1);
        if (s.empty()) return r;
    }
    std::size_t pos = 0;
    long v = 0;
    try {
        v = std::stol(s, &pos);
    } catch (const std::exception&) {
        pos = std::string::npos;
    }
    // "c+2147483647" would overflow int: any index this far out is off every track anyway.
    if (pos == s.size() && std::abs(v) > 100000000L) pos = std::string::npos;
    if (pos != s.size())
        throw CaseError(where + "'" + t + "' is not a sleeper index (expected N, c, c+N or c-N)");
    r.index = v;
    return r;
}

std::optional<StackField> stack_field(const std::string& key) {
    static const std::pair<const char*, StackField> fields[] = {
        {"pad.stiffness", StackField::pad_stiffness},
        {"pad.damping", StackField::pad_damping},
        {"sleeper.mass", StackField::sleeper_mass},
        {"ballast.stiffness", StackField::ballast_stiffness},
        {"ballast.damping", StackField::ballast_damping},
        {"ballast.mass", StackField::ballast_mass},
        {"subgrade.stiffness", StackField::subgrade_stiffness},
        {"subgrade.damping", StackField::subgrade_damping},
        {"usp.stiffness", StackField::usp_stiffness},
        {"usp.bedding_modulus", StackField::usp_bedding_modulus},
        {"usp.damping", StackField::usp_damping},
        {"mat.stiffness", StackField::mat_stiffness},
        {"mat.damping", StackField::mat_damping}};
    for (const auto& [k, f] : fields)
        if (key == k) return f;
    return std::nullopt;
}

double parse_for(const std::string& key, const std::string& text, const std::string& where) {
    try {
        return parse_number(*find_key(key), text);
    } catch (const std::invalid_argument& ex) {
        throw CaseError(where + key + " = '" + text + "': " + ex.what());
    }
}

// `SLEEPERS: KEY = VALUE` (override) or `A..B: KEY = V1 -> V2` (ramp).
SleeperChange sleeper_change(const Entry& e, bool ramp) {
    const char* what = ramp ? "track.ramp" : "track.override";
    SleeperChange c;
    c.where = e.origin + ": " + what + " = '" + e.text + "': ";
    const auto colon = e.text.find(':');
    const auto eq = e.text.find('=');
    if (colon == std::string::npos || eq == std::string::npos || eq < colon)
        throw CaseError(c.where + "expected 'SLEEPERS: KEY = VALUE'");
    const std::string sl = trim(e.text.substr(0, colon));
    if (auto dots = sl.find(".."); dots != std::string::npos) {
        c.first = sleeper_ref(sl.substr(0, dots), c.where);
        c.last = sleeper_ref(sl.substr(dots + 2), c.where);
    } else {
        c.first = c.last = sleeper_ref(sl, c.where);
    }
    const std::string key = trim(e.text.substr(colon + 1, eq - colon - 1));
    const std::string value = trim(e.text.substr(eq + 1));
    const std::string where = e.origin + ": " + what + ": ";
    const auto f = stack_field(key);
    if (!f)
        throw CaseError(where + "'" + key + "' cannot vary per sleeper" +
                        (ramp ? "" : " (see docs/case-file.md)"));
    c.field = *f;
    const bool layer = *f == StackField::usp_stiffness || *f == StackField::usp_bedding_modulus ||
                       *f == StackField::mat_stiffness;
    if (!ramp) {
        c.value_from = c.value_to = parse_for(key, value, where);
        if (layer && !std::isfinite(c.value_from))
            throw CaseError(where + key + " = '" + value +
                            "': expected a finite stiffness > 0 (a layer on these sleepers)");
        return c;
    }
    const auto arrow = value.find("->");
    if (arrow == std::string::npos)
        throw CaseError(where + "expected 'A..B: KEY = V1 -> V2', got '" + e.text + "'");
    c.value_from = parse_for(key, trim(value.substr(0, arrow)), where);
    c.value_to = parse_for(key, trim(value.substr(arrow + 2)), where);
    if (std::isinf(c.value_from) || std::isinf(c.value_to))
        throw CaseError(where + "a ramp needs finite values");
    return c;
}

void Reader::read(const std::string& key, std::vector<SleeperChange>& f) {
    const bool ramp = key == "track.ramp";
    f.clear();
    for (const auto& e : cv.repeated(key)) {
        try {
            f.push_back(sleeper_change(e, ramp));
        } catch (const CaseError& ex) {
            errors.push_back(ex.what());
        }
    }
}

// `NAME: KEY = VALUE`, one override of a design option. The value is checked against its key by
// applying it to a copy of the case's values, as the study will (input/design_options.cpp).
DesignOverride design_override(const CaseValues& cv, const Entry& e, std::string& name,
                               std::string& where) {
    where = e.origin + ": design.option = '" + e.text + "': ";
    const auto colon = e.text.find(':');
    const auto eq = e.text.find('=');
    if (colon == std::string::npos || eq == std::string::npos || eq < colon)
        throw CaseError(where + "expected 'NAME: KEY = VALUE' (e.g. 'soft: pad.preset = slab-40')");
    name = trim(e.text.substr(0, colon));
    const bool name_ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ||
               ch == '.' || ch == '+';
    });
    if (!name_ok)
        throw CaseError(where + "the option's name '" + name +
                        "' must be letters, digits, '-', '_', '.' or '+' (no blanks)");
    DesignOverride o{trim(e.text.substr(colon + 1, eq - colon - 1)), trim(e.text.substr(eq + 1)),
                     e.origin};
    const KeySpec* spec = find_key(o.key);
    if (!spec) throw CaseError(where + "unknown key '" + o.key + "'" + did_you_mean(o.key));
    if (o.key.rfind("design.", 0) == 0)
        throw CaseError(where + "an option changes the track, the vehicle or the run; the [design] "
                                "keys are the study's own and hold for every option");
    if (spec->kind == Kind::Repeated)
        throw CaseError(where + "'" + o.key +
                        "' may appear many times and cannot be an option's override");
    if (o.value.empty()) throw CaseError(where + "expected a value after '='");
    CaseValues copy = cv;
    copy.set(o.key, o.value, e.origin + " (design.option " + name + ")");
    return o;
}

void Reader::read(const std::string& key, std::vector<DesignOption>& f) {
    f.clear();
    for (const auto& e : cv.repeated(key)) {
        try {
            std::string name, where;
            DesignOverride o = design_override(cv, e, name, where);
            auto it = std::find_if(f.begin(), f.end(),
                                   [&](const DesignOption& d) { return d.name == name; });
            if (it == f.end()) {
                f.push_back({name, {}, where});
                it = f.end() - 1;
            }
            for (const auto& prev : it->sets)
                if (prev.key == o.key)
                    throw CaseError(where + "option '" + name + "' sets " + o.key +
                                    " twice (first at " + prev.origin + ")");
            it->sets.push_back(std::move(o));
        } catch (const CaseError& ex) {
            errors.push_back(ex.what());
        }
    }
}

// The rail preset fills E, I, A, mass and W_foot that are not given.
void resolve_rail(const CaseValues& cv, RailKeys& r) {
    const RailPreset& p = rail_preset(r.preset);
    r.E = cv.number_opt("rail.E").value_or(210e9);
    r.I = cv.number_opt("rail.I").value_or(p.I);
    r.A = cv.number_opt("rail.A").value_or(p.A);
    r.mass = cv.number_opt("rail.mass").value_or(p.mass);
    r.W_foot = cv.number_opt("rail.W_foot").value_or(p.W_foot);
}

// paper.printed_values is relative to the file that sets it (an included file's own folder).
void resolve_printed_values(Case& c) {
    auto& f = c.paper.printed_values;
    if (f == "-") f.clear();
    if (f.empty() || f.front() == '/') return;
    const std::string origin = c.source.origin("paper.printed_values");
    const auto colon = origin.rfind(':');
    if (colon == std::string::npos || origin.rfind("--set", 0) == 0) return;
    const auto slash = origin.rfind('/', colon);
    if (slash != std::string::npos) f = origin.substr(0, slash + 1) + f;
}

} // namespace

// ---- names -------------------------------------------------------------------------------------

std::string_view name(RailModel v) {
    return word(rail_model, v);
}
std::string_view name(Foundation v) {
    return word(foundation, v);
}
std::string_view name(VehicleModel v) {
    return word(vehicle_model, v);
}
std::string_view name(ContactLawKind v) {
    return word(contact_law, v);
}
std::string_view name(DefectType v) {
    return word(defect_type, v);
}
std::string_view name(SolverMethod v) {
    return word(solver_method, v);
}
std::string_view name(OnOff v) {
    return word(on_off, v);
}
std::string_view name(HTrackFrom v) {
    return word(h_track_from, v);
}
std::string_view name(DynamicSource v) {
    return word(dynamic_source, v);
}
std::string_view name(TrackQuality v) {
    return word(track_quality, v);
}
std::string_view name(CompareVary v) {
    return word(compare_vary, v);
}
std::string_view name(PaperReference v) {
    return word(paper_reference, v);
}

// ---- provenance --------------------------------------------------------------------------------

Provenance::Provenance(const CaseValues& cv) : file_(cv.file()) {
    for (const auto& k : schema())
        if (cv.is_set(k.key)) {
            auto r = cv.repeated(k.key);
            if (!r.empty()) given_[k.key] = r.back();
        } else if (auto e = cv.preset_entry(k.key)) {
            given_[k.key] = *e;
        }
}

std::string Provenance::origin(std::string_view key) const {
    auto it = given_.find(key);
    return it == given_.end() ? "default" : it->second.origin;
}

std::string Provenance::where(std::string_view key) const {
    auto it = given_.find(key);
    const KeySpec* k = find_key(std::string(key));
    const std::string text = it != given_.end() ? it->second.text : (k ? k->def : "");
    return (it != given_.end() ? it->second.origin : file_ + " (default)") + ": " +
           std::string(key) + " = '" + text + "': ";
}

void Provenance::note(std::string_view key, std::string text, std::string origin) {
    given_[std::string(key)] = Entry{std::move(text), std::move(origin)};
}

void Case::check_required() const {
    if (missing.empty()) return;
    const KeySpec* k = find_key(missing.front());
    throw CaseError(file() + ": required key '" + missing.front() + "' is missing (" + k->help +
                    (k->unit.empty() ? "" : ", in " + k->unit) + ")");
}

namespace {
// [profile]: a relative file against the case file that gives it, and the keys that only make
// sense together (docs/dynamics.md, "A measured profile under the wheels").
void check_profile(const CaseValues& cv, Case& c, std::vector<std::string>& errors) {
    auto& p = c.profile;
    for (std::string* t : {&p.file, &p.channel, &p.x_unit, &p.z_unit})
        if (*t == "-") t->clear();
    const bool chord_keys = p.chord || p.chord_behind || p.chord_ahead;
    if (p.file.empty()) {
        for (const char* k :
             {"profile.channel", "profile.x_unit", "profile.z_unit", "profile.from", "profile.to",
              "profile.taper", "profile.chord", "profile.chord_behind", "profile.chord_ahead"})
            if (cv.is_set(k))
                errors.push_back(c.where(k) + "belongs to a measured profile; give profile.file");
        return;
    }
    const std::string origin = cv.origin("profile.file");
    const auto colon = origin.rfind(':');
    if (!std::filesystem::path(p.file).is_absolute() && colon != std::string::npos &&
        origin != "--set") {
        const auto dir = std::filesystem::path(origin.substr(0, colon)).parent_path();
        p.file = (dir / p.file).lexically_normal().string();
    }
    if (p.from && p.to && !(*p.to > *p.from))
        errors.push_back(c.where("profile.to") + "the section must end after profile.from");
    if (p.ends == ProfileEnds::taper && !p.taper)
        errors.push_back(c.where("profile.ends") + "a taper needs its length, profile.taper");
    if (p.ends == ProfileEnds::refuse && p.taper)
        errors.push_back(c.where("profile.taper") + "a taper needs profile.ends = taper");
    if (p.kind == ProfileKind::level && chord_keys)
        errors.push_back(c.where(p.chord ? "profile.chord" : "profile.chord_behind") +
                         "a chord belongs to a versine record; give profile.kind = versine");
    if (p.kind == ProfileKind::versine) {
        const bool asym = p.chord_behind || p.chord_ahead;
        if (asym && p.chord)
            errors.push_back(c.where("profile.chord") +
                             "give either profile.chord or profile.chord_behind and "
                             "profile.chord_ahead, not both");
        else if (asym && !(p.chord_behind && p.chord_ahead))
            errors.push_back(
                c.where(p.chord_behind ? "profile.chord_behind" : "profile.chord_ahead") +
                "an asymmetric chord needs both profile.chord_behind and "
                "profile.chord_ahead");
        else if (!chord_keys)
            errors.push_back(c.where("profile.kind") +
                             "a versine record needs its chord: profile.chord (symmetric) or "
                             "profile.chord_behind and profile.chord_ahead");
    }
}
// [pad]: the viscoelastic model's datasheet keys belong to it, and its damping comes from the fit
// (docs/theory.md, "Viscoelastic rail pads"). The fit itself, which can refuse the values, is
// study/build_track.cpp's.
std::string trimmed(std::string_view t) {
    const auto a = t.find_first_not_of(" \t"), b = t.find_last_not_of(" \t");
    return a == std::string_view::npos ? std::string() : std::string(t.substr(a, b - a + 1));
}

// pad.curve's text "F:d, F:d, ..." as (force [N], compression [m]) pairs, checked: units given,
// the first point 0:0, forces and compressions rising (docs/theory.md, "Nonlinear rail pads").
void parse_pad_curve(Case& c, std::vector<std::string>& errors) {
    const std::string where = c.where("pad.curve");
    const std::string& text = c.pad.curve;
    std::size_t start = 0;
    for (int n = 1; start <= text.size(); ++n) {
        const auto comma = text.find(',', start);
        const std::string item = trimmed(std::string_view(text).substr(
            start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma == std::string::npos ? text.size() + 1 : comma + 1;
        const auto colon = item.find(':');
        const std::string at = "point " + std::to_string(n) + " '" + item + "': ";
        if (colon == std::string::npos || item.find(':', colon + 1) != std::string::npos) {
            errors.push_back(where + at + "expected FORCE:COMPRESSION, e.g. 20kN:0.3mm");
            return;
        }
        std::pair<double, double> pt;
        const std::string parts[2] = {trimmed(item.substr(0, colon)),
                                      trimmed(item.substr(colon + 1))};
        const Dimension dims[2] = {dim::force, dim::length};
        const char* names[2] = {"a force (kN, N)", "a compression (mm, m)"};
        for (int i = 0; i < 2; ++i) {
            try {
                const Quantity q = parse_quantity(parts[i]);
                if (!q.has_unit && q.value != 0)
                    throw std::invalid_argument("a bare number is ambiguous here: expected " +
                                                std::string(names[i]) + " with its unit");
                (i == 0 ? pt.first : pt.second) = parse_value(parts[i], dims[i]);
            } catch (const std::invalid_argument& e) {
                errors.push_back(where + at + e.what());
                return;
            }
        }
        if (!c.pad_curve.empty()) {
            const auto& prev = c.pad_curve.back();
            if (!(pt.first > prev.first) || !(pt.second > prev.second)) {
                errors.push_back(where + at +
                                 "the curve must rise: each point needs a larger force and a "
                                 "larger compression than the one before");
                return;
            }
        } else if (pt.first != 0 || pt.second != 0) {
            errors.push_back(where + at + "the curve must start at 0kN:0mm (the unloaded pad)");
            return;
        }
        c.pad_curve.push_back(pt);
    }
    if (c.pad_curve.size() < 2)
        errors.push_back(where + "expected at least two points, the first 0kN:0mm");
}

// [pad] with pad.model = nonlinear: the curve and the clamping force replace pad.stiffness.
void check_nonlinear_pad(const CaseValues& cv, Case& c, std::vector<std::string>& errors) {
    auto& p = c.pad;
    if (cv.has_value("pad.stiffness"))
        errors.push_back(c.where("pad.stiffness") +
                         "a nonlinear pad's stiffness is the slope of its curve (pad.curve); "
                         "remove pad.stiffness (and a pad.preset that sets it)");
    std::erase(c.missing, std::string("pad.stiffness"));
    p.stiffness = std::numeric_limits<double>::quiet_NaN();
    if (p.curve.empty() || p.curve == "-")
        errors.push_back(c.where("pad.model") +
                         "a nonlinear pad needs its load-deflection curve, pad.curve = "
                         "0kN:0mm, F2:d2, ...");
    else
        parse_pad_curve(c, errors);
    if (!p.clamping_force)
        errors.push_back(c.where("pad.model") +
                         "a nonlinear pad needs pad.clamping_force (the fastening's toe load per "
                         "rail seat; 0 for an unclamped pad)");
    else if (c.pad_curve.size() >= 2 && !(*p.clamping_force < c.pad_curve.back().first))
        errors.push_back(c.where("pad.clamping_force") +
                         "expected a force below the last point "
                         "of pad.curve (" +
                         std::to_string(c.pad_curve.back().first / 1e3) +
                         " kN): the curve must reach beyond the clamped state");
    if (!p.secant_loads.empty() &&
        (p.secant_loads.size() != 2 || !(p.secant_loads[1] > p.secant_loads[0])))
        errors.push_back(c.where("pad.secant_loads") +
                         "expected two loads F1, F2 with F2 > F1 (e.g. 18kN, 68kN)");
    if (!std::isinf(c.rail.seat_stiffness))
        errors.push_back(c.where("rail.seat_stiffness") +
                         "a nonlinear pad sits directly under the rail; expected "
                         "rail.seat_stiffness = rigid (the compliance belongs in pad.curve)");
    if (c.track.foundation == Foundation::continuous)
        errors.push_back(c.where("track.foundation") + "a nonlinear pad needs discrete sleepers");
    for (const auto* list : {&c.track.override_, &c.track.ramp})
        for (const auto& ch : *list)
            if (ch.field == StackField::pad_stiffness)
                errors.push_back(ch.where + "a nonlinear pad's stiffness is its curve; "
                                            "pad.stiffness cannot change per sleeper");
}

// The datasheet keys of a viscoelastic layer (`layer` = pad, usp, mat; `noun` names it): the
// points its Maxwell branches are fitted to, no dashpot of its own, not even per sleeper.
void check_datasheet(const CaseValues& cv, const Case& c, const std::string& layer,
                     const std::string& noun, StackField damping, const std::vector<double>& ks,
                     const std::vector<double>& fs, const std::vector<double>& etas,
                     std::vector<std::string>& errors) {
    const std::string K = layer + ".dynamic_stiffness", F = layer + ".dynamic_frequency",
                      E = layer + ".loss_factor", D = layer + ".damping";
    for (const std::string& k : {K, F})
        if (!cv.has_value(k))
            errors.push_back(c.where(layer + ".model") + "a viscoelastic " + noun + " needs " + k +
                             " (the datasheet point its standard linear solid is fitted to)");
    if (cv.has_value(D) && cv.number(D) != 0)
        errors.push_back(c.where(D) + "a viscoelastic " + noun +
                         "'s damping is its fitted Maxwell branch; give " + E + " (at " + F +
                         ") instead of a dashpot, and " + D +
                         " = 0 where an included file sets one");
    if (ks.size() != fs.size() && !fs.empty() && !ks.empty())
        errors.push_back(c.where(F) + std::to_string(fs.size()) + " frequencies for " +
                         std::to_string(ks.size()) + " values of " + K +
                         "; expected one frequency per value");
    if (cv.has_value(E) && etas.size() != ks.size() && !ks.empty())
        errors.push_back(c.where(E) + std::to_string(etas.size()) + " loss factors for " +
                         std::to_string(ks.size()) + " datasheet points (" + K +
                         "); expected one per point, or none");
    for (const auto* list : {&c.track.override_, &c.track.ramp})
        for (const auto& ch : *list)
            if (ch.field == damping && (ch.value_from != 0 || ch.value_to != 0))
                errors.push_back(ch.where + "a viscoelastic " + noun + " has no " + D +
                                 " to change");
}

void check_pad(const CaseValues& cv, Case& c, std::vector<std::string>& errors) {
    const auto& p = c.pad;
    if (p.model != PadModel::nonlinear) {
        if (p.zone) // auto (case_used.ini writes it) is no value
            errors.push_back(c.where("pad.zone") +
                             "belongs to a nonlinear pad; give pad.model = nonlinear");
        for (const char* k : {"pad.curve", "pad.secant_loads"})
            if (cv.has_value(k))
                errors.push_back(c.where(k) +
                                 "belongs to a nonlinear pad; give pad.model = nonlinear");
    }
    if (p.model != PadModel::viscoelastic) {
        if (p.loss_factor.size() > 1)
            errors.push_back(c.where("pad.loss_factor") +
                             "a Kelvin pad has one hysteretic loss factor; several belong to a "
                             "viscoelastic pad's datasheet points (pad.model = viscoelastic)");
        for (const char* k : {"pad.dynamic_stiffness", "pad.dynamic_frequency"})
            if (cv.has_value(k))
                errors.push_back(c.where(k) +
                                 "belongs to a viscoelastic pad; give pad.model = viscoelastic");
        if (p.model == PadModel::nonlinear) check_nonlinear_pad(cv, c, errors);
        return;
    }
    check_datasheet(cv, c, "pad", "pad", StackField::pad_damping, p.dynamic_stiffness,
                    p.dynamic_frequency, p.loss_factor, errors);
    if (!std::isinf(c.rail.seat_stiffness))
        errors.push_back(
            c.where("rail.seat_stiffness") +
            "a viscoelastic pad sits directly under the rail; expected "
            "rail.seat_stiffness = rigid (the compliance belongs in the pad's values)");
}
// [usp], [mat]: a layer is there when its stiffness is given, in exactly one form; its damping
// belongs to it (docs/theory.md, "Under-sleeper pads and ballast mats").
void check_layers(const CaseValues& cv, Case& c, std::vector<std::string>& errors) {
    const bool usp_k = c.usp.stiffness.has_value(), usp_b = c.usp.bedding_modulus.has_value();
    if (usp_k && usp_b)
        errors.push_back(c.where("usp.bedding_modulus") +
                         "the under-sleeper pad is already given by usp.stiffness (" +
                         c.source.origin("usp.stiffness") +
                         "); expected exactly one of usp.stiffness and usp.bedding_modulus");
    // A track.override or track.ramp may add the layer on some sleepers; its damping is then the
    // layer's there.
    auto added = [&](StackField a, StackField b) {
        for (const auto* list : {&c.track.override_, &c.track.ramp})
            for (const auto& ch : *list)
                if (ch.field == a || ch.field == b) return true;
        return false;
    };
    if (!usp_k && !usp_b && cv.has_value("usp.damping") && c.usp.damping != 0 &&
        !added(StackField::usp_stiffness, StackField::usp_bedding_modulus))
        errors.push_back(c.where("usp.damping") +
                         "belongs to an under-sleeper pad; give usp.stiffness or "
                         "usp.bedding_modulus (or usp.damping = 0 where an included file sets "
                         "one)");
    if (!c.mat.stiffness && cv.has_value("mat.damping") && c.mat.damping != 0 &&
        !added(StackField::mat_stiffness, StackField::mat_stiffness))
        errors.push_back(c.where("mat.damping") +
                         "belongs to a ballast mat; give mat.stiffness (or mat.damping = 0 where "
                         "an included file sets one)");
    // A viscoelastic USP or mat: its datasheet; a Kelvin one has none.
    struct Layer {
        const char* layer;
        const char* noun;
        LayerModel model;
        bool present;
        StackField damping;
        const std::vector<double>&ks, &fs, &etas;
    };
    const Layer layers[] = {
        {"usp", "under-sleeper pad", c.usp.model, usp_k || usp_b, StackField::usp_damping,
         c.usp.dynamic_stiffness, c.usp.dynamic_frequency, c.usp.loss_factor},
        {"mat", "ballast mat", c.mat.model, c.mat.stiffness.has_value(), StackField::mat_damping,
         c.mat.dynamic_stiffness, c.mat.dynamic_frequency, c.mat.loss_factor}};
    for (const auto& l : layers) {
        const std::string L = l.layer;
        if (l.model != LayerModel::viscoelastic) {
            for (const char* k : {".dynamic_stiffness", ".dynamic_frequency", ".loss_factor"})
                if (cv.has_value(L + k))
                    errors.push_back(c.where(L + k) + "belongs to a viscoelastic " + l.noun +
                                     "; give " + L + ".model = viscoelastic");
            continue;
        }
        if (!l.present)
            errors.push_back(
                c.where(L + ".model") + "a viscoelastic " + l.noun +
                " needs its static stiffness (" +
                (L == "usp" ? "usp.stiffness or usp.bedding_modulus" : "mat.stiffness") +
                "), which its fit starts from");
        check_datasheet(cv, c, L, l.noun, l.damping, l.ks, l.fs, l.etas, errors);
    }
    const std::pair<const char*, const std::optional<double>*> given[] = {
        {"usp.stiffness", &c.usp.stiffness},
        {"usp.bedding_modulus", &c.usp.bedding_modulus},
        {"mat.stiffness", &c.mat.stiffness}};
    for (const auto& [k, v] : given)
        if (*v && !std::isfinite(**v))
            errors.push_back(c.where(k) +
                             "expected a finite value (leave the key out for no layer)");
}
// A key given with a value other than its default (case_used.ini writes every default back).
bool departs_from_default(const CaseValues& cv, const std::string& key) {
    if (!cv.has_value(key)) return false;
    const KeySpec* k = find_key(key);
    if (cv.text(key) == k->def) return false;
    try {
        const auto v = cv.number_opt(key);
        return !(v && *v == parse_number(*k, k->def));
    } catch (const std::invalid_argument&) {
        return true; // the default is a word or there is none
    }
}

// [slab] with track.foundation = slab: the slab's keys are required, the sleeper's stack below
// the pad does not exist; without it the slab's keys belong to no model.
void check_slab(const CaseValues& cv, Case& c, std::vector<std::string>& errors) {
    const char* slab_keys[] = {"slab.width", "slab.thickness",          "slab.youngs_modulus",
                               "slab.mass",  "slab.foundation_modulus", "slab.foundation_damping"};
    if (c.track.foundation != Foundation::slab) {
        for (const char* k : slab_keys)
            if (departs_from_default(cv, k))
                errors.push_back(c.where(k) + "belongs to a slab track; give track.foundation = "
                                              "slab (or leave the key out)");
        return;
    }
    std::erase(c.missing, std::string("ballast.stiffness"));
    const std::pair<const char*, const std::optional<double>*> required[] = {
        {"slab.width", &c.slab.width},
        {"slab.thickness", &c.slab.thickness},
        {"slab.youngs_modulus", &c.slab.youngs_modulus},
        {"slab.foundation_modulus", &c.slab.foundation_modulus}};
    for (const auto& [k, v] : required) {
        if (!*v)
            errors.push_back(c.where("track.foundation") + "a slab track needs " + k + " (" +
                             find_key(k)->help + ")");
        else if (!std::isfinite(**v))
            errors.push_back(c.where(k) + "expected a finite value");
    }
    for (const char* k :
         {"ballast.stiffness", "ballast.damping", "ballast.loss_factor", "ballast.mass",
          "ballast.shear_stiffness", "ballast.shear_damping", "sleeper.mass", "sleeper.stiffness",
          "sleeper.bearing_area", "usp.stiffness", "usp.bedding_modulus", "usp.damping",
          "mat.stiffness", "mat.damping", "subgrade.stiffness", "subgrade.damping",
          "subgrade.loss_factor", "track.foundation_modulus", "track.foundation_damping"})
        if (departs_from_default(cv, k))
            errors.push_back(c.where(k) +
                             "belongs to a ballasted track; a slab track's rail seat is the pad "
                             "on the slab (the slab's support is slab.foundation_modulus and "
                             "slab.foundation_damping): remove it");
    if (c.pad.model == PadModel::nonlinear)
        errors.push_back(c.where("pad.model") +
                         "a nonlinear pad is modelled on sleepers only; on a slab track expected "
                         "pad.model = kelvin or viscoelastic");
    for (const auto* list : {&c.track.override_, &c.track.ramp})
        for (const auto& ch : *list)
            if (ch.field != StackField::pad_stiffness && ch.field != StackField::pad_damping)
                errors.push_back(ch.where +
                                 "a slab track changes only pad.stiffness and pad.damping per "
                                 "rail seat (it has no sleeper mass, ballast or subgrade)");
}

} // namespace

// ---- the conversion ----------------------------------------------------------------------------

Case to_case(const CaseValues& cv) {
    Case c;
    c.source = Provenance(cv);
    std::vector<std::string> errors;
    Reader r{cv, c, errors};
    for (const auto& b : bindings()) b.read(r);
    resolve_rail(cv, c.rail);
    c.sdof_damping_ratio_given = cv.is_set("sdof.damping_ratio");
    c.pad_loss_factor_given = cv.has_value("pad.loss_factor");
    c.track_given = (cv.has_value("pad.stiffness") || cv.has_value("pad.curve")) &&
                    cv.has_value("ballast.stiffness") && cv.has_value("sleeper.spacing");
    check_profile(cv, c, errors);
    check_pad(cv, c, errors);
    check_layers(cv, c, errors);
    check_slab(cv, c, errors);
    resolve_printed_values(c);
    if (errors.size() == 1) throw CaseError(errors.front());
    if (!errors.empty()) {
        std::string m = std::to_string(errors.size()) + " problems in the case:";
        for (const auto& e : errors) m += "\n  " + e;
        throw CaseError(m);
    }
    return c;
}

std::vector<std::string> sections::of(std::initializer_list<std::vector<std::string>> parts) {
    std::vector<std::string> out;
    for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
}

std::vector<std::string> unread_keys(const CaseValues& cv, const std::vector<std::string>& reads,
                                     const std::string& command) {
    std::string list;
    for (const auto& r : reads) list += (list.empty() ? "[" : ", [") + r + "]";
    std::vector<std::string> out;
    const std::string own = cv.file() + ":";
    for (const auto& k : schema()) {
        const std::string sec = k.key.substr(0, k.key.find('.'));
        if (std::find(reads.begin(), reads.end(), sec) != reads.end()) continue;
        for (const auto& e : cv.repeated(k.key))
            // Given by hand: --set (the CLI), case.set (the Python module), or the file itself.
            if (e.origin.rfind("--set", 0) == 0 || e.origin.rfind("case.set", 0) == 0 ||
                e.origin.rfind(own, 0) == 0)
                out.push_back(e.origin + ": " + k.key + " is not read by `trackdyn " + command +
                              "` (it reads " + list + ")");
    }
    return out;
}

std::vector<BindingInfo> case_bindings() {
    std::vector<BindingInfo> out;
    for (const auto& b : bindings()) out.push_back({b.key, b.section, b.fields});
    return out;
}

} // namespace trackdyn::input
