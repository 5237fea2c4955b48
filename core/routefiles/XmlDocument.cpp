#include "routefiles/XmlDocument.h"

#include "routefiles/LibXmlInit.h"
#include "routefiles/NumberText.h"
#include "util/Error.h"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <cstring>

namespace passage::core {
namespace {

std::string trimmed(const std::string& s)
{
    const std::size_t b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

bool isElement(const xmlNode* n, const char* name)
{
    return n->type == XML_ELEMENT_NODE && std::strcmp(reinterpret_cast<const char*>(n->name), name) == 0;
}

/// The first error libxml2 reports: later ones (such as "premature end of
/// data" at the end of the file) follow from it and point at the wrong line.
struct FirstError {
    bool seen = false;
    int line = 0;
    std::string message;
};

void recordFirstError(void* userData, xmlErrorPtr error)
{
    auto* ctxt = static_cast<xmlParserCtxtPtr>(userData);
    auto* first = ctxt ? static_cast<FirstError*>(ctxt->_private) : nullptr;
    if (!first || first->seen || !error)
        return;
    first->seen = true;
    first->line = error->line;
    first->message = error->message ? trimmed(error->message) : "not well-formed";
}

void collect(const xmlNode* node, const char* ns, const char* name, std::vector<xmlNode*>& out)
{
    for (xmlNode* c = node->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE)
            continue;
        if (isElement(c, name) && namespaceOf(c) == ns)
            out.push_back(c);
        collect(c, ns, name, out);
    }
}

} // namespace

XmlDocument::XmlDocument(const std::string& text, const std::string& where) : where_(where)
{
    ensureLibXmlInitialised();
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt)
        throw InputError(where + ": cannot create an XML parser");
    // A structured handler on this context only (not libxml2's global one,
    // which other threads may use) keeps the first error and stops libxml2
    // printing to stderr. NONET and no NOENT: no external fetches and no
    // entity expansion from untrusted files.
    FirstError first;
    ctxt->_private = &first;
    ctxt->sax->serror = recordFirstError;
    ctxt->sax->initialized = XML_SAX2_MAGIC;
    doc_ = xmlCtxtReadMemory(ctxt, text.data(), static_cast<int>(text.size()), nullptr, nullptr,
                             XML_PARSE_NONET | XML_PARSE_NOWARNING);
    if (!doc_ || !ctxt->wellFormed) {
        const xmlError* last = xmlCtxtGetLastError(ctxt);
        std::string message =
            first.seen ? first.message : (last && last->message ? trimmed(last->message) : "not well-formed");
        // libxml2's own limit (XML_PARSE_HUGE stays off): say it as a limit,
        // not as advice to turn the option on.
        if (message.find("Excessive depth") != std::string::npos)
            message = "elements nested deeper than " + std::to_string(kMaxXmlDepth) + " levels; expected at most " +
                      std::to_string(kMaxXmlDepth);
        const int line = first.seen ? first.line : (last ? last->line : 0);
        if (doc_)
            xmlFreeDoc(doc_);
        doc_ = nullptr;
        xmlFreeParserCtxt(ctxt);
        throw InputError(where + ": line " + std::to_string(line) + ": malformed XML: " + message
                         + " (expected a well-formed XML document)");
    }
    xmlFreeParserCtxt(ctxt);
    if (!xmlDocGetRootElement(doc_)) {
        xmlFreeDoc(doc_);
        doc_ = nullptr;
        throw InputError(where + ": line 1: malformed XML: no root element");
    }
}

XmlDocument::~XmlDocument()
{
    if (doc_)
        xmlFreeDoc(doc_);
}

xmlNode* XmlDocument::root() const
{
    return xmlDocGetRootElement(doc_);
}

std::string XmlDocument::place(const xmlNode* node) const
{
    return where_ + ": line " + std::to_string(xmlGetLineNo(node)) + ": ";
}

std::optional<double> XmlDocument::number(const xmlNode* node, const char* attribute, const std::string& what) const
{
    const std::optional<std::string> text = attributeText(node, attribute);
    if (!text)
        return std::nullopt;
    const std::optional<double> value = parseNumber(*text);
    if (!value)
        throw InputError(place(node) + what + ": <" + localName(node) + "> attribute '" + attribute + "' is '" + *text
                         + "', expected a number");
    return value;
}

std::optional<double> XmlDocument::numberText(const xmlNode* node, const std::string& what) const
{
    const std::string text = elementText(node);
    const std::optional<double> value = parseNumber(text);
    if (!value)
        throw InputError(place(node) + what + ": <" + localName(node) + "> holds '" + text + "', expected a number");
    return value;
}

std::string localName(const xmlNode* node)
{
    return node && node->name ? reinterpret_cast<const char*>(node->name) : "";
}

std::string namespaceOf(const xmlNode* node)
{
    return node && node->ns && node->ns->href ? reinterpret_cast<const char*>(node->ns->href) : "";
}

std::vector<xmlNode*> childElements(const xmlNode* node, const char* name)
{
    std::vector<xmlNode*> out;
    for (xmlNode* c = node ? node->children : nullptr; c; c = c->next)
        if (isElement(c, name))
            out.push_back(c);
    return out;
}

xmlNode* firstChildElement(const xmlNode* node, const char* name)
{
    for (xmlNode* c = node ? node->children : nullptr; c; c = c->next)
        if (isElement(c, name))
            return c;
    return nullptr;
}

std::vector<xmlNode*> descendantsInNamespace(const xmlNode* node, const char* ns, const char* name)
{
    std::vector<xmlNode*> out;
    if (node)
        collect(node, ns, name, out);
    return out;
}

std::optional<std::string> attributeText(const xmlNode* node, const char* name)
{
    // Unqualified attributes only: RTZ, GPX and our extensions use no
    // namespaced attributes.
    xmlChar* value = xmlGetNoNsProp(node, reinterpret_cast<const xmlChar*>(name));
    if (!value)
        return std::nullopt;
    std::string text(reinterpret_cast<const char*>(value));
    xmlFree(value);
    return text;
}

std::string elementText(const xmlNode* node)
{
    xmlChar* content = xmlNodeGetContent(node);
    if (!content)
        return {};
    std::string text(reinterpret_cast<const char*>(content));
    xmlFree(content);
    return trimmed(text);
}

} // namespace passage::core
