#pragma once

#include <string>

struct _xmlTextWriter;
struct _xmlBuffer;

namespace passage::core {

/// A thin RAII wrapper around libxml2's xmlTextWriter writing into memory:
/// escaping, encoding and nesting are libxml2's, so the output is always
/// well-formed. Every call checks libxml2's return code and throws
/// std::runtime_error on failure (out of memory; not an input error).
class XmlWriter {
public:
    XmlWriter();
    ~XmlWriter();
    XmlWriter(const XmlWriter&) = delete;
    XmlWriter& operator=(const XmlWriter&) = delete;

    void startElement(const std::string& name);
    void attribute(const std::string& name, const std::string& value);
    void attribute(const std::string& name, double value, int decimals = 9);
    void text(const std::string& value);
    /// <name>value</name>
    void textElement(const std::string& name, const std::string& value);
    void endElement();
    /// Closes all open elements and the document; returns the UTF-8 text.
    std::string finish();

private:
    void check(int rc, const char* what) const;

    _xmlBuffer* buffer_ = nullptr;
    _xmlTextWriter* writer_ = nullptr;
};

} // namespace passage::core
