#include "util/JsonInput.h"

#include "util/Error.h"

#include <set>
#include <vector>

namespace passage::core {
namespace {

using Json = nlohmann::json;

/// Where the parser is: one frame per open array or object, so a refusal
/// can name the key path (grid.stages, features[3].geometry).
class JsonPathTracker {
public:
    JsonPathTracker(const std::string& where) : where_(where) {}

    bool onEvent(int depth, Json::parse_event_t event, const Json& parsed)
    {
        switch (event) {
        case Json::parse_event_t::object_start:
        case Json::parse_event_t::array_start:
            if (depth >= kMaxJsonDepth)
                throw InputError(where_ + path() + ": JSON nested deeper than " +
                                 std::to_string(kMaxJsonDepth) + " levels of arrays and objects; expected at most " +
                                 std::to_string(kMaxJsonDepth));
            frames_.push_back(Frame{event == Json::parse_event_t::object_start, {}, 0, {}});
            break;
        case Json::parse_event_t::key: onKey(parsed.get<std::string>()); break;
        case Json::parse_event_t::object_end:
        case Json::parse_event_t::array_end:
            frames_.pop_back();
            nextElement();
            break;
        case Json::parse_event_t::value: nextElement(); break;
        }
        return true;
    }

    std::string path() const
    {
        std::string p;
        for (const Frame& f : frames_) {
            if (f.isObject && !f.key.empty())
                p += (p.empty() ? "" : ".") + f.key.substr(0, kMaxQuotedChars + 1);
            else if (!f.isObject)
                p += "[" + std::to_string(f.index) + "]";
        }
        return p.empty() ? "" : " at '" + quotedExcerpt(p) + "'";
    }

private:
    struct Frame {
        bool isObject;
        std::string key;
        std::size_t index;
        std::set<std::string> keys;
    };

    void onKey(const std::string& key)
    {
        Frame& f = frames_.back();
        f.key = key;
        if (!f.keys.insert(key).second)
            throw InputError(where_ + path() + ": key given twice; expected each key once per object");
    }

    void nextElement()
    {
        if (!frames_.empty() && !frames_.back().isObject)
            ++frames_.back().index;
    }

    std::string where_;
    std::vector<Frame> frames_;
};

std::string syntaxPart(const std::string& what)
{
    const auto pos = what.find("syntax error");
    return pos == std::string::npos ? what : what.substr(pos);
}

} // namespace

std::string quotedExcerpt(const std::string& text)
{
    if (text.size() <= kMaxQuotedChars)
        return text;
    std::size_t cut = kMaxQuotedChars;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut;  // not inside a UTF-8 sequence
    return text.substr(0, cut) + "… (" + std::to_string(text.size()) + " characters)";
}

std::string jsonExcerpt(const Json& value)
{
    // Invalid UTF-8 in a bare --set word (found by fuzz_voyage) made dump()
    // throw type_error 316 out of the error message being built.
    return quotedExcerpt(value.dump(-1, ' ', false, Json::error_handler_t::replace));
}

std::string lineAndColumn(const std::string& text, std::size_t offset)
{
    offset = std::min(offset, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Json parseJsonInput(const std::string& text, const std::string& where)
{
    JsonPathTracker tracker(where);
    const Json::parser_callback_t callback = [&tracker](int depth, Json::parse_event_t event, Json& parsed) {
        return tracker.onEvent(depth, event, parsed);
    };
    try {
        return Json::parse(text, callback);
    } catch (const Json::parse_error& e) {
        throw InputError(where + ": " + lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0) + ": malformed JSON (" +
                         quotedExcerpt(syntaxPart(e.what())) + ")");
    } catch (const Json::out_of_range& e) {
        // nlohmann-json's only out_of_range while parsing: a number beyond a double (1e400).
        const std::string what = e.what();
        const auto number = what.find("number overflow");
        throw InputError(where + tracker.path() + ": number out of range for a double (" +
                         quotedExcerpt(number == std::string::npos ? what : what.substr(number)) +
                         "); expected a finite number, at most about 1.8e308");
    }
}

} // namespace passage::core
