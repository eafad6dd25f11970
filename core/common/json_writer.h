#pragma once
// A streaming JSON text writer, for outputs that grow with the data: `rigscope-cli bounds --json` over
// thousands of samples. Building a QJsonObject tree and serialising it cost 10 ms of a 600-frame run that
// takes 80 ms in all; appending text directly costs a fraction of that.
//
// The layout is QJsonDocument's Indented one (four spaces per level, `"key": value`), so the output reads
// like the other commands', except that a 3-vector sits on one line. Numbers are written as the shortest text that
// parses back to the same double (std::to_chars), as QJsonDocument does; a non-finite number, which JSON cannot hold,
// is written as null. Strings are UTF-8 and escaped as JSON requires (quote, backslash, control characters).
//
// The caller nests begin/end calls correctly and gives a key before every value inside an object
// (asserted in debug builds); the writer does not validate beyond that.

#include <string>
#include <string_view>
#include <vector>

namespace rigscope {

class JsonWriter {
public:
    void beginObject();
    void endObject();
    void beginArray();
    void endArray();
    // Inside an object: the key of the next value.
    void key(std::string_view name);
    void value(double number);
    void value(std::string_view text);
    void value(const char* text) { value(std::string_view(text)); }
    void null();
    // Three numbers as one array on one line, as `[x, y, z]` would take three lines otherwise.
    void vector3(double x, double y, double z);

    // The text so far; after the outermost end*(), the whole document with a trailing newline.
    const std::string& text() const { return m_text; }

private:
    struct Level {
        bool array = false;
        bool empty = true;
    };
    void beforeValue();
    void open(char bracket, bool array);
    void close(char bracket);
    void newline();
    void appendNumber(double number);
    void appendString(std::string_view text);

    std::string m_text;
    std::vector<Level> m_levels;
    bool m_afterKey = false;
};

} // namespace rigscope
