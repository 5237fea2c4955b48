#include "routefiles/PassagePlanExtension.h"

#include "util/UtcTime.h"
#include "routefiles/PassageNamespace.h"
#include "routefiles/XmlWriter.h"
#include "util/Error.h"

namespace passage::core {

std::string passageName(const char* local)
{
    return std::string(kPassagePrefix) + ":" + local;
}

void writePassagePlan(XmlWriter& w, const Route& route)
{
    w.startElement(passageName("plan"));
    if (!route.strategy.empty())
        w.attribute("strategy", route.strategy);
    if (!route.ship.empty())
        w.attribute("ship", route.ship);
    if (!route.departureTimeIso.empty())
        w.attribute("departureTime", route.departureTimeIso);
    for (const auto& [key, value] : route.provenance) {
        w.startElement(passageName("provenance"));
        w.attribute("key", key);
        w.attribute("value", value);
        w.endElement();
    }
    w.endElement();
}

void readPassagePlan(const XmlDocument& doc, const xmlNode* container, Route& route)
{
    for (const xmlNode* plan : descendantsInNamespace(container, kPassageNamespace, "plan")) {
        route.strategy = attributeText(plan, "strategy").value_or(route.strategy);
        route.ship = attributeText(plan, "ship").value_or(route.ship);
        if (const std::optional<std::string> departure = attributeText(plan, "departureTime")) {
            if (!parseUtcTime(*departure))
                throw InputError(doc.place(plan) + "passage plan extension: departureTime '" + *departure +
                                 "', expected an ISO 8601 date and time such as 2026-12-14T18:00:00Z");
            route.departureTimeIso = *departure;
        }
        for (const xmlNode* p : childElements(plan, "provenance"))
            route.provenance.emplace_back(attributeText(p, "key").value_or(""), attributeText(p, "value").value_or(""));
    }
}

} // namespace passage::core
