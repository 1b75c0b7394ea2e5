#pragma once
// Private to toon/scene: reads one JSON object of a scene file, every error naming the key's path
// and the file (the strict reader's one way of failing).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <celray/error.hpp>

namespace celray {

using nlohmann::json;

// Reads one JSON object whose keys are all known; every read names the key path in its error.
class ObjectReader {
public:
    ObjectReader(const json& value, std::string path, const std::string& source) : value_(value), path_(std::move(path)), source_(source) {
        if (!value.is_object()) fail(path_, "expected an object, got " + typeName(value));
    }

    // Call after all reads: any key not read is unknown.
    void rejectUnknownKeys(const std::vector<std::string>& known) const {
        for (auto it = value_.begin(); it != value_.end(); ++it) {
            if (std::find(known.begin(), known.end(), it.key()) == known.end()) {
                std::string list;
                for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
                fail(join(it.key()), "unknown key (known keys here: " + list + ")");
            }
        }
    }

    bool has(const char* key) const { return value_.contains(key); }
    const json& at(const char* key) const { return value_.at(key); }
    std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    const std::string& source() const { return source_; }
    const std::string& path() const { return path_; }  // this object's own key path ("" at the top)

    void number(const char* key, float& out) const {
        if (!has(key)) return;
        const json& v = at(key);
        if (!v.is_number()) fail(join(key), "expected a number, got " + typeName(v));
        if (!toFloat(v, out)) fail(join(key), "must be finite and within float range");
    }
    void integer(const char* key, int& out) const {
        if (!has(key)) return;
        const json& v = at(key);
        if (!v.is_number_integer()) fail(join(key), "expected an integer, got " + typeName(v));
        // An unsigned above LLONG_MAX would wrap to a negative number that looks in range.
        if (v.is_number_unsigned() && v.get<unsigned long long>() > (1ULL << 31) - 1) fail(join(key), "integer out of range");
        const auto n = v.get<long long>();
        if (n < -(1LL << 31) || n > (1LL << 31) - 1) fail(join(key), "integer out of range");
        out = int(n);
    }
    void boolean(const char* key, bool& out) const {
        if (!has(key)) return;
        const json& v = at(key);
        if (!v.is_boolean()) fail(join(key), "expected true or false, got " + typeName(v));
        out = v.get<bool>();
    }
    void string(const char* key, std::string& out) const {
        if (!has(key)) return;
        const json& v = at(key);
        if (!v.is_string()) fail(join(key), "expected a string, got " + typeName(v));
        out = v.get<std::string>();
        // A path with a NUL would open only what comes before it: another file than the one named.
        if (out.find('\0') != std::string::npos) fail(join(key), "contains a NUL character (\\u0000)");
    }
    std::vector<float> numbers(const char* key, std::size_t minCount, std::size_t maxCount) const {
        const json& v = at(key);
        const std::string what = minCount == maxCount ? std::to_string(minCount) : std::to_string(minCount) + " or " + std::to_string(maxCount);
        if (!v.is_array() || v.size() < minCount || v.size() > maxCount)
            fail(join(key), "expected an array of " + what + " numbers, got " + describe(v));
        std::vector<float> out;
        for (const json& e : v) {
            if (!e.is_number()) fail(join(key), "expected an array of " + what + " numbers, got an element that is " + typeName(e));
            float f = 0.0f;
            if (!toFloat(e, f)) fail(join(key), "elements must be finite and within float range");
            out.push_back(f);
        }
        return out;
    }
    void vec3(const char* key, glm::vec3& out) const {
        if (!has(key)) return;
        const auto v = numbers(key, 3, 3);
        out = glm::vec3(v[0], v[1], v[2]);
    }

    // Through double: converting a double beyond float range straight to float is undefined.
    static bool toFloat(const json& v, float& out) {
        const double d = v.get<double>();
        if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max())) return false;
        out = float(d);
        return true;
    }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw fileError(source_, echoed(key) + ": " + what);
    }

    static std::string typeName(const json& v) {
        switch (v.type()) {
            case json::value_t::null: return "null";
            case json::value_t::boolean: return "a boolean";
            case json::value_t::string: return "a string";
            case json::value_t::array: return "an array";
            case json::value_t::object: return "an object";
            case json::value_t::number_float: return "a number";
            case json::value_t::number_integer:
            case json::value_t::number_unsigned: return "an integer";
            default: return "an unsupported value";
        }
    }
    static std::string describe(const json& v) {
        return v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v);
    }

private:
    const json& value_;
    std::string path_;
    const std::string& source_;
};

}  // namespace celray
