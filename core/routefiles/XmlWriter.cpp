#include "routefiles/XmlWriter.h"

#include "routefiles/LibXmlInit.h"
#include "routefiles/NumberText.h"

#include <libxml/xmlwriter.h>

#include <stdexcept>

namespace passage::core {
namespace {

const xmlChar* xml(const std::string& s)
{
    return reinterpret_cast<const xmlChar*>(s.c_str());
}

} // namespace

XmlWriter::XmlWriter()
{
    ensureLibXmlInitialised();
    buffer_ = xmlBufferCreate();
    if (!buffer_)
        throw std::runtime_error("XML writer: cannot allocate a buffer");
    writer_ = xmlNewTextWriterMemory(buffer_, 0);
    if (!writer_) {
        xmlBufferFree(buffer_);
        throw std::runtime_error("XML writer: cannot create the libxml2 writer");
    }
    check(xmlTextWriterSetIndent(writer_, 1), "set indent");
    check(xmlTextWriterSetIndentString(writer_, BAD_CAST "  "), "set indent string");
    check(xmlTextWriterStartDocument(writer_, "1.0", "UTF-8", nullptr), "start document");
}

XmlWriter::~XmlWriter()
{
    if (writer_)
        xmlFreeTextWriter(writer_);
    if (buffer_)
        xmlBufferFree(buffer_);
}

void XmlWriter::check(int rc, const char* what) const
{
    if (rc < 0)
        throw std::runtime_error(std::string("XML writer: libxml2 failed to ") + what);
}

void XmlWriter::startElement(const std::string& name)
{
    check(xmlTextWriterStartElement(writer_, xml(name)), "start an element");
}

void XmlWriter::attribute(const std::string& name, const std::string& value)
{
    check(xmlTextWriterWriteAttribute(writer_, xml(name), xml(value)), "write an attribute");
}

void XmlWriter::attribute(const std::string& name, double value, int decimals)
{
    attribute(name, trimmedFixedText(value, decimals));
}

void XmlWriter::text(const std::string& value)
{
    check(xmlTextWriterWriteString(writer_, xml(value)), "write text");
}

void XmlWriter::textElement(const std::string& name, const std::string& value)
{
    check(xmlTextWriterWriteElement(writer_, xml(name), xml(value)), "write an element");
}

void XmlWriter::endElement()
{
    check(xmlTextWriterEndElement(writer_), "end an element");
}

std::string XmlWriter::finish()
{
    check(xmlTextWriterEndDocument(writer_), "end the document");
    // Freeing the writer flushes it into the buffer.
    xmlFreeTextWriter(writer_);
    writer_ = nullptr;
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buffer_)),
                       static_cast<std::size_t>(xmlBufferLength(buffer_)));
}

} // namespace passage::core
