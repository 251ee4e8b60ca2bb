#include "app/sweep.hpp"

#include "app/case_file.hpp"
#include "app/schema.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>

namespace trackdyn::app::sweep {

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::size_t a = 0;
    for (;;) {
        const auto b = s.find(sep, a);
        out.push_back(trim(s.substr(a, b == std::string::npos ? std::string::npos : b - a)));
        if (b == std::string::npos) break;
        a = b + 1;
    }
    return out;
}

// The number at the start of `text` and the unit suffix after it ("20kN/mm" -> 20, "kN/mm").
std::pair<double, std::string> split_unit(const std::string& text) {
    const char* b = text.c_str();
    char* e = nullptr;
    const double v = std::strtod(b, &e);
    return {v, trim(std::string(e))};
}

std::string fmt(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

bool whole(const std::string& s, unsigned long long& v) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
        return false;
    v = std::stoull(s);
    return true;
}

std::string kind_name(const KeySpec& k) {
    switch (k.kind) {
    case Kind::Number:
        return "a quantity";
    case Kind::List:
        return "a list";
    case Kind::Integer:
        return "a whole number";
    case Kind::Choice: {
        std::string c;
        for (const auto& x : k.choices) c += (c.empty() ? "" : ", ") + x;
        return "a choice (one of " + c + ")";
    }
    case Kind::Text:
        return "a text";
    case Kind::Repeated:
        return "a repeated key";
    }
    return "?";
}

// Fills display / display_unit from the texts of a Number key: the user's unit when all share it.
void set_display(Vary& v, const KeySpec& spec) {
    std::string unit;
    bool same = true;
    for (std::size_t i = 0; i < v.texts.size(); ++i) {
        const auto u = split_unit(v.texts[i]).second;
        if (i == 0) unit = u;
        same = same && u == unit;
    }
    v.display.clear();
    for (const auto& t : v.texts)
        v.display.push_back(same ? split_unit(t).first : parse_number(spec, t));
    v.display_unit = same && !unit.empty() ? unit : spec.unit;
}

} // namespace

Vary parse_vary(const std::string& option) {
    Vary v;
    v.option = "--vary " + option;
    const std::string head = v.option + ": ";
    const auto eq = option.find('=');
    if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument(head + "expected KEY=VALUES, e.g. --vary pad.stiffness="
                                           "20kN/mm,60kN/mm or --vary vehicle.speed=lin:100km/h:"
                                           "350km/h:6");
    v.key = trim(option.substr(0, eq));
    const std::string values = trim(option.substr(eq + 1));
    const KeySpec* spec = find_key(v.key);
    if (!spec)
        throw std::invalid_argument(head + "unknown key '" + v.key + "'; did you mean '" +
                                    nearest_key(v.key) + "'? (`trackdyn keys` lists them all)");
    if (spec->kind == Kind::List || spec->kind == Kind::Repeated)
        throw std::invalid_argument(head + "'" + v.key + "' is " + kind_name(*spec) +
                                    " key and cannot be varied (its values contain commas)");
    if (values.empty()) throw std::invalid_argument(head + "no values after '='");

    auto prefix = [&](const char* p) { return values.rfind(p, 0) == 0; };
    if (prefix("lin:") || prefix("log:")) {
        const bool lg = prefix("log:");
        const std::string form = std::string(lg ? "log" : "lin") + ":A:B:N";
        if (spec->kind != Kind::Number)
            throw std::invalid_argument(
                head + "'" + v.key + "' is " + kind_name(*spec) +
                ", not a quantity: a numeric range cannot vary it; give a list of its values" +
                (spec->kind == Kind::Integer ? " (or seeds:A..B)" : ""));
        const auto parts = split(values, ':');
        unsigned long long n = 0;
        if (parts.size() != 4 || !whole(parts[3], n) || n < 2 || n > 100000)
            throw std::invalid_argument(head + "malformed range '" + values + "': expected " +
                                        form + " with A and B " + describe(spec->dim) +
                                        " and N a whole number >= 2, e.g. " +
                                        (lg ? "log:20kN/mm:500kN/mm:8" : "lin:100km/h:350km/h:6"));
        double a = 0, b = 0;
        for (int i = 1; i <= 2; ++i) {
            try {
                (i == 1 ? a : b) = parse_number(*spec, parts[static_cast<std::size_t>(i)]);
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(head + (i == 1 ? "A" : "B") + " = '" +
                                            parts[static_cast<std::size_t>(i)] + "': " + e.what());
            }
        }
        if (lg && !(a > 0 && b > 0))
            throw std::invalid_argument(head + "a log range needs A > 0 and B > 0");
        if (!std::isfinite(a) || !std::isfinite(b))
            throw std::invalid_argument(head + "a range needs finite end points");
        // Generate in the user's unit when both ends carry the same one (the table and the
        // charts then show 20, 40, ... kN/mm), else in SI.
        auto [pa, ua] = split_unit(parts[1]);
        auto [pb, ub] = split_unit(parts[2]);
        std::string unit = ua;
        if (ua != ub) {
            pa = a, pb = b;
            unit.clear();
        }
        for (unsigned long long i = 0; i < n; ++i) {
            const double f = static_cast<double>(i) / static_cast<double>(n - 1);
            double x = lg ? pa * std::pow(pb / pa, f) : pa + (pb - pa) * f;
            if (i == n - 1) x = pb; // the end point exactly as written
            v.texts.push_back(fmt(x) + unit);
        }
    } else if (prefix("seeds:")) {
        if (spec->kind != Kind::Integer)
            throw std::invalid_argument(head + "'" + v.key + "' is " + kind_name(*spec) +
                                        ", not a whole number: seeds:A..B needs an integer key "
                                        "such as irregularity.seed");
        const std::string r = values.substr(6);
        const auto dots = r.find("..");
        unsigned long long a = 0, b = 0;
        if (dots == std::string::npos || !whole(trim(r.substr(0, dots)), a) ||
            !whole(trim(r.substr(dots + 2)), b) || a > b)
            throw std::invalid_argument(head + "malformed seed range '" + values +
                                        "': expected seeds:A..B with whole numbers A <= B, e.g. "
                                        "seeds:1..50");
        if (static_cast<double>(a) < spec->lo || static_cast<double>(b) > spec->hi ||
            b - a >= 1000000)
            throw std::invalid_argument(head + "seeds out of range: expected " + fmt(spec->lo) +
                                        " to " + fmt(spec->hi) + ", at most 10^6 of them");
        for (unsigned long long s = a; s <= b; ++s) v.texts.push_back(std::to_string(s));
        v.seeds = true;
    } else {
        v.texts = split(values, ',');
        for (const auto& t : v.texts) {
            if (t.empty())
                throw std::invalid_argument(head + "an empty value in the list '" + values + "'");
            try {
                if (spec->kind == Kind::Number) {
                    parse_number(*spec, t);
                } else if (spec->kind == Kind::Integer) {
                    unsigned long long x = 0;
                    const bool neg = t[0] == '-';
                    if (!whole(neg ? t.substr(1) : t, x))
                        throw std::invalid_argument("expected a whole number");
                    const double d = neg ? -static_cast<double>(x) : static_cast<double>(x);
                    if (d < spec->lo || d > spec->hi)
                        throw std::invalid_argument("out of range " + fmt(spec->lo) + " to " +
                                                    fmt(spec->hi));
                } else if (spec->kind == Kind::Choice) {
                    if (std::find(spec->choices.begin(), spec->choices.end(), t) ==
                        spec->choices.end())
                        throw std::invalid_argument("expected " + kind_name(*spec));
                }
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(head + "value '" + t + "': " + e.what());
            }
        }
    }
    if (spec->kind == Kind::Number) {
        for (const auto& t : v.texts) {
            try {
                parse_number(*spec, t); // a generated value outside the key's range
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(head + "value '" + t + "': " + e.what());
            }
        }
        set_display(v, *spec);
    } else if (spec->kind == Kind::Integer) {
        for (const auto& t : v.texts) v.display.push_back(std::stod(t));
        v.display_unit = std::string(1, '-');
    }
    return v;
}

std::vector<std::vector<std::size_t>> factorial(const std::vector<Vary>& v) {
    std::vector<std::vector<std::size_t>> rows;
    std::size_t total = 1;
    for (const auto& x : v) total *= x.texts.size();
    if (v.empty() || total == 0) return rows;
    std::vector<std::size_t> idx(v.size(), 0);
    for (std::size_t r = 0; r < total; ++r) {
        rows.push_back(idx);
        for (std::size_t k = v.size(); k-- > 0;) { // the last key varies fastest
            if (++idx[k] < v[k].texts.size()) break;
            idx[k] = 0;
        }
    }
    return rows;
}

std::uint64_t fnv1a(const std::string& text) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ULL;
    }
    return h;
}

Moments moments(const std::vector<double>& x) {
    if (x.empty()) throw std::invalid_argument("statistics of an empty ensemble");
    Moments m;
    m.n = x.size();
    const double n = static_cast<double>(m.n);
    double s = 0;
    for (double v : x) s += v;
    m.mean = s / n;
    if (m.n < 2) return m;
    double q = 0;
    for (double v : x) q += (v - m.mean) * (v - m.mean);
    m.std = std::sqrt(q / (n - 1));
    m.se_mean = m.std / std::sqrt(n);
    m.se_std = m.std / std::sqrt(2 * (n - 1));
    return m;
}

double mean_plus_t(const Moments& m, double t) {
    return m.mean + t * m.std;
}

double mean_plus_t_se(const Moments& m, double t) {
    if (m.n < 2) return 0;
    const double n = static_cast<double>(m.n);
    return m.std * std::sqrt(1 / n + t * t / (2 * (n - 1)));
}

double percentile(std::vector<double> x, double p) {
    if (x.empty()) throw std::invalid_argument("percentile of an empty ensemble");
    if (!(p >= 0 && p <= 1)) throw std::invalid_argument("percentile: p must be in [0, 1]");
    std::sort(x.begin(), x.end());
    const double h = (static_cast<double>(x.size()) - 1) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, x.size() - 1);
    return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

double normal_quantile(double p) {
    if (!(p > 0 && p < 1)) throw std::invalid_argument("normal_quantile: p must be in (0, 1)");
    constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                            1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                            6.680131188771972e+01, -1.328068155288572e+01};
    constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                            -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                            3.754408661907416e+00};
    const double plow = 0.02425;
    double x = 0;
    if (p < plow || p > 1 - plow) {
        const double q = std::sqrt(-2 * std::log(p < plow ? p : 1 - p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
        if (p > 1 - plow) x = -x;
    } else {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    }
    // One Halley step on Phi(x) - p (Acklam): brings 1e-9 to full double accuracy.
    const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
    const double u = e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
    return x - u / (1 + x * u / 2);
}

double percentile_se(const Moments& m, double p) {
    if (m.n < 2 || p <= 0 || p >= 1) return 0;
    const double z = normal_quantile(p);
    const double phi = std::exp(-z * z / 2) / std::sqrt(2 * std::numbers::pi);
    return m.std * std::sqrt(p * (1 - p) / static_cast<double>(m.n)) / phi;
}

bool percentile_resolved(std::size_t n, double p) {
    return static_cast<double>(n) * std::min(p, 1 - p) >= 5 - 1e-9;
}

std::size_t percentile_min_n(double p) {
    const double q = std::min(p, 1 - p);
    if (q <= 0) return static_cast<std::size_t>(-1);
    return static_cast<std::size_t>(std::ceil(5 / q - 1e-9));
}

} // namespace trackdyn::app::sweep
