#pragma once
// Internal to the OBJ reader (obj_parse.hpp): its lines, tokens, numbers and face corners.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace celray::obj {

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string_view trimmed(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

inline std::string shown(std::string_view s) {
    std::string out(s.substr(0, 40));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    return out;
}

// A line continued with a backslash before its newline ends where the continuation does.
inline bool continues(const char* data, const char* newline) {
    const char* last = newline;
    if (last > data && last[-1] == '\r') --last;
    return last > data && last[-1] == '\\';
}

// Logical lines of one chunk, joined across "\" continuations, numbered as the file counts them.
class ChunkLines {
public:
    ChunkLines(const char* begin, const char* end, std::size_t firstLine) : begin_(begin), p_(begin), end_(end), line_(firstLine) {}

    bool next(std::string_view& line, std::size_t& number) {
        if (p_ >= end_) return false;
        number = line_;
        std::string_view physical = take();
        if (!endsContinued(physical)) {
            line = physical;
            return true;
        }
        joined_.clear();
        while (endsContinued(physical) && p_ < end_) {
            joined_.append(physical.data(), physical.size() - 1).push_back(' ');
            physical = take();
        }
        joined_.append(physical.data(), physical.size());
        line = joined_;
        return true;
    }
    std::size_t nextLine() const { return line_; }

private:
    std::string_view take() {
        const char* start = p_;
        const void* newline = std::memchr(p_, '\n', std::size_t(end_ - p_));
        const char* stop = newline ? static_cast<const char*>(newline) : end_;
        p_ = newline ? stop + 1 : end_;
        ++line_;
        std::string_view s(start, std::size_t(stop - start));
        if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
        return s;
    }
    static bool endsContinued(std::string_view s) { return !s.empty() && s.back() == '\\'; }

    const char* begin_;
    const char* p_;
    const char* end_;
    std::size_t line_;
    std::string joined_;
};

class Tokens {
public:
    explicit Tokens(std::string_view s) : p_(s.data()), end_(s.data() + s.size()) {}
    std::string_view next() {
        while (p_ < end_ && isSpace(*p_)) ++p_;
        const char* start = p_;
        while (p_ < end_ && !isSpace(*p_)) ++p_;
        return std::string_view(start, std::size_t(p_ - start));
    }
    std::string_view rest() const { return trimmed(std::string_view(p_, std::size_t(end_ - p_))); }

private:
    const char* p_;
    const char* end_;
};

constexpr long long kIndexSaturation = 1LL << 40;

// A corner's components, as written ("7", "7/2", "7//3", "-1/-1/-1"); 0 where absent.
struct CornerText {
    long long index[3] = {0, 0, 0};
    bool present[3] = {false, false, false};
};

// The fast path of every corner: false when it is malformed (cornerProblem() then says why).
inline bool readCorner(std::string_view corner, CornerText& out) {
    int part = 0;
    const char* p = corner.data();
    const char* const end = p + corner.size();
    while (true) {
        const char* const start = p;
        const bool negative = p < end && *p == '-';
        if (p < end && (*p == '+' || *p == '-')) ++p;
        const char* const digits = p;
        long long magnitude = 0;
        for (; p < end && static_cast<unsigned>(*p - '0') < 10u; ++p) magnitude = std::min(magnitude * 10 + (*p - '0'), kIndexSaturation);
        if (p == start) {
            if (part == 0) return false;  // no vertex index
        } else {
            if (p == digits) return false;  // a sign alone
            out.index[part] = negative ? -magnitude : magnitude;
            out.present[part] = true;
        }
        if (p == end) return true;
        if (*p != '/' || ++part == 3) return false;
        ++p;
    }
}

// What is wrong with a corner readCorner() refused ("" when it is well formed).
inline std::string cornerProblem(std::string_view corner, CornerText& out) {
    int part = 0;
    std::size_t i = 0;
    while (true) {
        const std::size_t slash = corner.find('/', i);
        const std::string_view text = corner.substr(i, slash == std::string_view::npos ? std::string_view::npos : slash - i);
        if (part == 0 && text.empty()) return "face corner '" + shown(corner) + "' has no vertex index";
        if (!text.empty()) {
            std::size_t k = (text[0] == '+' || text[0] == '-') ? 1 : 0;
            if (k == text.size()) return "face corner '" + shown(corner) + "': '" + shown(text) + "' is not an index";
            long long magnitude = 0;
            for (; k < text.size(); ++k) {
                if (text[k] < '0' || text[k] > '9') return "face corner '" + shown(corner) + "': '" + shown(text) + "' is not an index";
                magnitude = std::min(magnitude * 10 + (text[k] - '0'), kIndexSaturation);
            }
            out.index[part] = text[0] == '-' ? -magnitude : magnitude;
            out.present[part] = true;
        }
        if (slash == std::string_view::npos) return "";
        if (++part == 3) return "face corner '" + shown(corner) + "' has more than three indices";
        i = slash + 1;
    }
}

// A float as strtof reads it, the whole token: plain decimal, finite, within float range
// (below it reads as zero or a denormal, as strtof gives).
inline std::string parseFloat(std::string_view t, float& value) {
    std::string_view digits = t;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (r.ec == std::errc::result_out_of_range && r.ptr == digits.data() + digits.size()) {
        value = std::strtof(std::string(t).c_str(), nullptr);
        if (std::isinf(value)) return "'" + shown(t) + "' is out of range for a float";
        return "";
    }
    if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || digits.empty()) return "'" + shown(t) + "' is not a float";
    if (!std::isfinite(value)) return "non-finite";
    return "";
}

// `count` numbers required, up to `allowed` read ("v x y z [w]", "vt u [v [w]]").
template <int N>
std::string parseVector(Tokens& in, const char* what, int required, float (&values)[N]) {
    for (int k = 0; k < N; ++k) {
        values[k] = 0.0f;
        const std::string_view t = in.next();
        if (t.empty()) {
            if (k < required) return std::string(what) + (required == 3 ? " has fewer than three numbers" : " has no numbers");
            return "";
        }
        const std::string problem = parseFloat(t, values[k]);
        if (problem == "non-finite") return std::string(what) + " has a non-finite value (NaN or inf)";
        if (!problem.empty()) return std::string(what) + " " + problem;
    }
    return "";
}

}  // namespace celray::obj
