#include "toon/scene/scene_json.hpp"

#include <map>
#include <vector>

#include <celray/error.hpp>

namespace celray {

namespace {

using nlohmann::json;

std::string parseErrorText(const json::exception& e) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line L, column C: ..."
    // (a number too large for a double is "[json.exception.out_of_range.406] number overflow ...").
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    return "malformed JSON: " + what;
}

// Watches a SAX pass over the document (nlohmann's json::sax_parse, which sees every key in
// document order with its decoded text) to know each key's path and which keys an object already
// has. A separate pass, not the DOM parser's callback: that callback costs a scan of the enclosing
// container at every object's end, quadratic in an array of 100,000 objects (12 s of a 5 MB scene).
class DuplicateKeyFinder : public nlohmann::json_sax<json> {
public:
    bool start_object(std::size_t) override { return push(true); }
    bool start_array(std::size_t) override { return push(false); }
    bool end_object() override { return pop(); }
    bool end_array() override { return pop(); }
    bool key(string_t& text) override {
        Frame& object = frames_.back();
        object.key = text;
        const auto [it, added] = object.keys.emplace(object.key, keyCount_);
        if (!added && !found) {
            found = true;
            path = join(object.path, object.key);
            firstKey = it->second;
            secondKey = keyCount_;
        }
        ++keyCount_;
        return true;
    }
    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    // The DOM parse that follows reports the error with its position.
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

    bool found = false;
    std::string path;
    std::size_t firstKey = 0, secondKey = 0;  // the n-th key of the document, from 0

private:
    struct Frame {
        bool object;
        std::string path;
        std::map<std::string, std::size_t> keys;  // key -> its number in the document
        std::string key;                          // the key whose value comes next
        std::size_t elements;                     // of an array: elements seen
    };

    static std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

    bool push(bool object) {
        frames_.push_back({object, childPath(), {}, "", 0});
        return true;
    }
    bool pop() {
        frames_.pop_back();
        return true;
    }
    bool value() {
        if (!frames_.empty() && !frames_.back().object) ++frames_.back().elements;
        return true;
    }

    // The path of the container starting now, counted as an element of an enclosing array.
    std::string childPath() {
        if (frames_.empty()) return "";
        Frame& parent = frames_.back();
        if (parent.object) return join(parent.path, parent.key);
        return parent.path + "[" + std::to_string(parent.elements++) + "]";
    }

    std::vector<Frame> frames_;
    std::size_t keyCount_ = 0;
};

// The line of the n-th key (from 0) in text the parser accepted: a key is a string followed by a
// colon. The parser's callback has no positions, so they are found again here, only on error.
std::size_t lineOfKey(const std::string& text, std::size_t wanted) {
    std::size_t line = 1, keys = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') ++line;
        if (text[i] != '"') continue;
        std::size_t end = i + 1;
        while (end < text.size() && text[end] != '"') end += text[end] == '\\' ? 2 : 1;
        std::size_t next = end + 1;
        while (next < text.size() && (text[next] == ' ' || text[next] == '\t' || text[next] == '\r' || text[next] == '\n')) ++next;
        if (next < text.size() && text[next] == ':' && keys++ == wanted) return line;
        i = end;  // strings hold no raw newline (the parser refuses control characters in them)
    }
    return 0;
}

// The deepest nesting of arrays and objects in the text, and the line where it is first reached;
// brackets inside strings do not count. Lexical only: the parser judges everything else.
struct Nesting {
    std::size_t depth = 0, line = 1;
};
Nesting deepestNesting(const std::string& text) {
    Nesting deepest;
    std::size_t depth = 0, line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
        } else if (c == '"') {
            while (++i < text.size() && text[i] != '"') i += text[i] == '\\' ? 1 : 0;
        } else if (c == '[' || c == '{') {
            if (++depth > deepest.depth) deepest = {depth, line};
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

}  // namespace

json parseSceneJson(const std::string& text, const std::string& source) {
    // The key paths the duplicate check keeps grow with the depth, so their memory grows with its
    // square (80 KB nested 40,000 deep took 2.5 GB): refuse such nesting before either parse.
    const Nesting nesting = deepestNesting(text);
    if (nesting.depth > kMaxSceneJsonDepth)
        throw fileError(source, "JSON nested " + std::to_string(nesting.depth) + " levels deep (line " + std::to_string(nesting.line) +
                                    "), more than the " + std::to_string(kMaxSceneJsonDepth) + " a scene file may nest");
    DuplicateKeyFinder duplicates;
    json root;
    try {
        root = json::parse(text);
        json::sax_parse(text, &duplicates);
    } catch (const json::exception& e) {
        throw fileError(source, parseErrorText(e));
    }
    if (duplicates.found) {
        const std::size_t first = lineOfKey(text, duplicates.firstKey), second = lineOfKey(text, duplicates.secondKey);
        const std::string where = first == second ? "twice on line " + std::to_string(first)
                                                  : "on lines " + std::to_string(first) + " and " + std::to_string(second);
        throw fileError(source, echoed(duplicates.path) + ": duplicate key, " + where + " (JSON would keep only the last; give each key once)");
    }
    return root;
}

}  // namespace celray
