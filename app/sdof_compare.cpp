// `trackdyn sdof --compare`: single mass against the full model. docs/sdof.md.
#include "app/sdof_compare.hpp"

#include "app/output.hpp"
#include "solver/sdof.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numeric>
#include <sstream>

namespace trackdyn::app {

namespace {
std::string fmt(const char* f, double a = 0, double b = 0, double c = 0, double d = 0) {
    char buf[512];
    std::snprintf(buf, sizeof buf, f, a, b, c, d);
    return buf;
}
// Free vibration kept after the dip, in natural periods of the single mass (as `trackdyn design`).
constexpr double after_periods = 2.0;
} // namespace

std::optional<double> good_from(const std::vector<double>& ratios,
                                const std::vector<double>& single_over_full, double tol) {
    std::vector<std::size_t> idx(ratios.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return ratios[a] > ratios[b]; });
    std::optional<double> from;
    for (std::size_t i : idx) {
        if (!(std::abs(single_over_full[i] - 1) <= tol)) break;
        from = ratios[i];
    }
    return from;
}

Comparison compare_models(const CaseValues& cv) {
    cv.check_required();
    if (cv.text("vehicle.model") != "unsprung")
        throw CaseError(cv.where("vehicle.model") +
                        "the comparison with the single-mass model needs vehicle.model = "
                        "unsprung (the paper's unsprung mass under a static load)");
    Comparison c;
    const SdofSetup s = sdof_setup(cv);
    c.track = derive_track(cv);
    c.model = s.model;
    const auto mu = cv.number_opt("vehicle.unsprung_mass");
    if (!mu)
        throw CaseError(cv.file() + ": key 'vehicle.unsprung_mass' is required for the comparison");
    c.model.m_nsm = *mu;
    if (cv.is_set("sdof.damping_ratio")) {
        c.zeta = cv.number("sdof.damping_ratio");
        c.zeta_source = "sdof.damping_ratio";
    } else {
        c.zeta = fe_damping_ratio(c.track, c.model);
        c.zeta_source = "FE track, u^T C u / u0^2 over 2 sqrt(h m)";
        if (c.zeta >= 0.95)
            throw CaseError(cv.where("pad.damping") +
                            "the track's damping gives a single-mass "
                            "damping ratio of " +
                            std::to_string(c.zeta) +
                            ", outside the single mass's range (< 0.95); set sdof.damping_ratio");
    }
    c.depth = cv.number("defect.depth");
    if (!(c.depth > 0))
        throw CaseError(cv.where("defect.depth") + "the comparison needs a dip, depth > 0");
    c.tolerance = cv.number("compare.tolerance");
    c.vary = cv.text("compare.vary");
    const double Tn = c.model.period();
    const auto ratios = cv.list("compare.ratios");
    const std::string origin = cv.origin("compare.ratios");

    std::vector<CaseValues> cases;
    std::vector<std::string> labels;
    for (double n : ratios) {
        CompareRow row;
        row.ratio = n;
        if (c.vary == "speed") {
            row.wavelength = cv.number("defect.wavelength");
            row.speed = row.wavelength / (n * Tn);
        } else {
            const auto V = cv.number_opt("vehicle.speed");
            if (!V)
                throw CaseError(cv.file() +
                                ": key 'vehicle.speed' is required with compare.vary = wavelength");
            row.speed = *V;
            row.wavelength = n * row.speed * Tn;
        }
        row.sm_undamped =
            solver::cosine_dip_response(c.model, 0.0, c.depth, n, after_periods, 2000).Q_max;
        row.sm_damped =
            solver::cosine_dip_response(c.model, c.zeta, c.depth, n, after_periods, 2000).Q_max;
        const CaseValues d = dip_case(cv, row.speed, row.wavelength, c.depth,
                                      after_periods * Tn * row.speed, origin);
        cases.push_back(undamped_case(d));
        cases.push_back(d);
        const std::string l = "compare.ratios: T1/Tn = " + fmt("%g", n) + " (V = " +
                              fmt("%.2f m/s, lambda = %.3f m", row.speed, row.wavelength) + ")";
        labels.push_back(l + ", undamped run");
        labels.push_back(l + ", damped run");
        c.rows.push_back(row);
    }
    const auto runs = full_model_runs(cases, labels);
    std::vector<double> ru, rd;
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
        c.rows[i].fm_undamped = runs[2 * i];
        c.rows[i].fm_damped = runs[2 * i + 1];
        ru.push_back(c.rows[i].ratio_undamped());
        rd.push_back(c.rows[i].ratio_damped());
    }
    c.P0 = c.rows.empty() ? 0 : c.rows.front().fm_damped.P0;
    c.good_from_undamped = good_from(ratios, ru, c.tolerance);
    c.good_from_damped = good_from(ratios, rd, c.tolerance);
    return c;
}

namespace {

std::string verdict(const std::optional<double>& from, double tol, const char* what) {
    const std::string pct = fmt("%.0f %%", 100 * tol);
    if (!from)
        return std::string("  ") + what + ": the single mass is not within " + pct +
               " of the full model at any swept T1/Tn (not even the largest)\n";
    return std::string("  ") + what + ": single mass within " + pct + " of the full model for " +
           fmt("T1/Tn >= %g", *from) + " (of the swept ratios)\n";
}

void print(const Comparison& c, const CaseValues& cv, std::ostream& out) {
    const auto& m = c.model;
    out << "trackdyn sdof --compare: " << cv.file() << "\n\n"
        << "single mass (the paper's eqs. 6-19):\n"
        << fmt("  m_NSM = %.1f kg (vehicle.unsprung_mass), m_TRACK = %.1f kg, h_TRACK = %.3f "
               "kN/mm, "
               "Tn = %.5f s\n",
               m.m_nsm, m.m_track, m.h_track / 1e6, m.period())
        << fmt("  damped: zeta = %.4f (", c.zeta) << c.zeta_source
        << fmt("; c = %.1f kN s/m)\n", c.track.c_rayleigh / 1e3)
        << "full model: `trackdyn run` of the case (" << cv.text("contact.law")
        << " contact), undamped (every damping key 0) and as given\n"
        << fmt("dip: depth a = %.3f mm; ", c.depth * 1e3)
        << (c.vary == "speed"
                ? fmt("lambda = %.3f m, V = lambda / (n Tn)",
                      c.rows.empty() ? 0 : c.rows.front().wavelength)
                : fmt("V = %.2f m/s, lambda = n V Tn", c.rows.empty() ? 0 : c.rows.front().speed))
        << fmt("; static wheel load P0 = %.2f kN\n", c.P0 / 1e3)
        << "peak dynamic increment max(F) - P0 over the dip and 2 Tn after it [kN]; ratio = "
           "single / full\n\n"
        << "   T1/Tn   V [km/h]  lambda [m] |   undamped: single     full  ratio |     damped: "
           "single     full  ratio\n";
    for (const auto& r : c.rows) {
        out << fmt("  %6.3f  %9.1f  %10.3f |", r.ratio, r.speed * 3.6, r.wavelength)
            << fmt("  %17.3f %8.3f %6.3f |", r.sm_undamped / 1e3, r.fm_undamped.increment / 1e3,
                   r.ratio_undamped())
            << fmt("  %17.3f %8.3f %6.3f", r.sm_damped / 1e3, r.fm_damped.increment / 1e3,
                   r.ratio_damped())
            << (r.fm_undamped.contact_lost || r.fm_damped.contact_lost ? "  contact lost" : "")
            << "\n";
    }
    out << "\nwhen the paper's quick method is good enough:\n"
        << verdict(c.good_from_undamped, c.tolerance, "undamped")
        << verdict(c.good_from_damped, c.tolerance, "damped");
    std::vector<std::string> seen;
    for (const auto& r : c.rows)
        for (const auto* f : {&r.fm_undamped, &r.fm_damped})
            for (const auto& w : f->warnings)
                if (std::find(seen.begin(), seen.end(), w) == seen.end()) {
                    out << fmt("warning (T1/Tn = %g): ", r.ratio) << w << "\n";
                    seen.push_back(w);
                }
}

nlohmann::json summary(const Comparison& c, const CaseValues& cv) {
    nlohmann::json j;
    j["command"] = "sdof --compare";
    j["case"] = cv.file();
    j["version"] = TRACKDYN_VERSION;
    j["m_nsm_kg"] = c.model.m_nsm;
    j["m_track_kg"] = c.model.m_track;
    j["h_track_N_per_m"] = c.model.h_track;
    j["Tn_s"] = c.model.period();
    j["damping_ratio"] = c.zeta;
    j["damping_ratio_source"] = c.zeta_source;
    j["c_track_rayleigh_N_s_per_m"] = c.track.c_rayleigh;
    j["depth_m"] = c.depth;
    j["static_wheel_load_N"] = c.P0;
    j["vary"] = c.vary;
    j["tolerance"] = c.tolerance;
    auto opt = [](const std::optional<double>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json();
    };
    j["good_from_ratio_undamped"] = opt(c.good_from_undamped);
    j["good_from_ratio_damped"] = opt(c.good_from_damped);
    j["rows"] = nlohmann::json::array();
    for (const auto& r : c.rows)
        j["rows"].push_back(
            {{"ratio", r.ratio},
             {"speed_m_per_s", r.speed},
             {"wavelength_m", r.wavelength},
             {"single_undamped_N", r.sm_undamped},
             {"full_undamped_N", r.fm_undamped.increment},
             {"ratio_undamped", r.ratio_undamped()},
             {"single_damped_N", r.sm_damped},
             {"full_damped_N", r.fm_damped.increment},
             {"ratio_damped", r.ratio_damped()},
             {"full_contact_lost", r.fm_undamped.contact_lost || r.fm_damped.contact_lost}});
    return j;
}

void write(const Comparison& c, const CaseValues& cv, const std::string& dir) {
    std::ostringstream csv, used;
    csv << std::setprecision(10)
        << "ratio_T1_Tn,speed_m_per_s,wavelength_m,single_undamped_N,full_undamped_N,"
           "ratio_undamped,single_damped_N,full_damped_N,ratio_damped\n";
    for (const auto& r : c.rows)
        csv << r.ratio << "," << r.speed << "," << r.wavelength << "," << r.sm_undamped << ","
            << r.fm_undamped.increment << "," << r.ratio_undamped() << "," << r.sm_damped << ","
            << r.fm_damped.increment << "," << r.ratio_damped() << "\n";
    cv.write_used(used);
    const nlohmann::json j = summary(c, cv);
    ensure_dir(dir);
    write_atomic(dir + "/compare.csv", csv.str());
    write_atomic(dir + "/case_used.ini", used.str());
    write_json(dir + "/summary.json", j);
    std::ostringstream gp;
    gp << "set datafile separator ','\nset grid\nset key outside bottom center horizontal\n"
       << "set xlabel 'T1/Tn (time on the dip / natural period of the single mass)'\n"
       << "set ylabel 'peak dynamic increment max(F) - P0 [kN]'\n"
       << "set y2label 'single / full'\nset ytics nomirror\nset y2tics\n"
       << "set y2range [0:*]\n"
       << "set title 'Single mass against the full model, a = " << fmt("%.2g", c.depth * 1e3)
       << " mm'\n"
       << "plot '" << dir << "/compare.csv' every ::1 using 1:($4/1e3) with linespoints lw 2 "
       << "dt 2 lc 1 title 'single, undamped', '' every ::1 using 1:($5/1e3) with linespoints "
       << "lw 2 lc 1 title 'full, undamped', '' every ::1 using 1:($7/1e3) with linespoints lw 2 "
       << "dt 2 lc 2 title 'single, damped', '' every ::1 using 1:($8/1e3) with linespoints lw 2 "
       << "lc 2 title 'full, damped', '' every ::1 using 1:6 axes x1y2 with points pt 6 ps 1.5 "
       << "lc 3 title 'ratio undamped', '' every ::1 using 1:9 axes x1y2 with points pt 7 lc 3 "
       << "title 'ratio damped', 1 axes x1y2 with lines dt 3 lc 0 notitle\n";
    plot_png(dir + "/compare.png", gp.str());
}

} // namespace

int sdof_compare(const CaseArgs& a, std::ostream& out, std::ostream&) {
    const CaseValues cv = CaseValues::load(a.case_file, a.sets);
    const Comparison c = compare_models(cv);
    print(c, cv, out);
    if (!a.out_dir.empty()) {
        write(c, cv, a.out_dir);
        out << "\nwritten: " << a.out_dir
            << "/{summary.json, compare.csv, compare.png, case_used.ini}\n";
    }
    return 0;
}

} // namespace trackdyn::app
