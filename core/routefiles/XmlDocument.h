#pragma once

#include <libxml/tree.h>

#include <optional>
#include <string>
#include <vector>

namespace passage::core {

/// The deepest element nesting accepted: libxml2's own limit without
/// XML_PARSE_HUGE (which passage never sets). A route file nests 6 levels.
inline constexpr int kMaxXmlDepth = 256;

/// A parsed XML document (libxml2 DOM) with helpers that turn missing or bad
/// values into InputErrors naming the file, the line and what was expected.
/// Network access and external entities are off: route files are untrusted.
class XmlDocument {
public:
    /// Throws InputError "<where>: line N: malformed XML: ..." when `text` is
    /// not well-formed.
    XmlDocument(const std::string& text, const std::string& where);
    ~XmlDocument();
    XmlDocument(const XmlDocument&) = delete;
    XmlDocument& operator=(const XmlDocument&) = delete;

    xmlNode* root() const;
    const std::string& where() const { return where_; }

    /// "<where>: line N: " for messages about `node`.
    std::string place(const xmlNode* node) const;

    /// An attribute as a number; nullopt when absent; throws InputError when
    /// present but not a number. `what` says what the number is for messages.
    std::optional<double> number(const xmlNode* node, const char* attribute, const std::string& what) const;
    /// The element's text as a number, same rules.
    std::optional<double> numberText(const xmlNode* node, const std::string& what) const;

private:
    xmlDoc* doc_ = nullptr;
    std::string where_;
};

/// The element's local name ("route" for <rtz:route>).
std::string localName(const xmlNode* node);
/// The element's namespace URI, "" when none.
std::string namespaceOf(const xmlNode* node);
/// Child elements with the given local name (any namespace), in order.
std::vector<xmlNode*> childElements(const xmlNode* node, const char* name);
/// The first child element with that local name, or nullptr.
xmlNode* firstChildElement(const xmlNode* node, const char* name);
/// Descendant elements in `ns` with the given local name, in document order.
std::vector<xmlNode*> descendantsInNamespace(const xmlNode* node, const char* ns, const char* name);
std::optional<std::string> attributeText(const xmlNode* node, const char* name);
/// The concatenated text content, trimmed.
std::string elementText(const xmlNode* node);

} // namespace passage::core
