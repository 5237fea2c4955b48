#include "panels/PortList.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace passage::ui {

PortList PortList::loadBundled(QString* error)
{
    return loadFile(QStringLiteral(":/passage/ports/ports.json"), error);
}

PortList PortList::loadFile(const QString& path, QString* error)
{
    PortList list;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot open: %2").arg(path, file.errorString());
        return list;
    }
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (doc.isNull()) {
        if (error)
            *error = QStringLiteral("%1: not JSON at offset %2: %3")
                         .arg(path)
                         .arg(parseError.offset)
                         .arg(parseError.errorString());
        return list;
    }
    const QJsonArray ports = doc.object().value(QStringLiteral("ports")).toArray();
    for (const QJsonValue& v : ports) {
        const QJsonObject o = v.toObject();
        const double lat = o.value(QStringLiteral("lat")).toDouble(NAN);
        const double lon = o.value(QStringLiteral("lon")).toDouble(NAN);
        const QString name = o.value(QStringLiteral("name")).toString();
        if (name.isEmpty() || !(std::abs(lat) <= 90.0) || !(std::abs(lon) <= 180.0)) {
            if (error)
                *error = QStringLiteral("%1: port %2 needs a name, lat in [-90, 90] and lon in [-180, 180]")
                             .arg(path)
                             .arg(list.entries_.size() + 1);
            continue;
        }
        list.entries_.push_back({name, o.value(QStringLiteral("country")).toString(),
                                 o.value(QStringLiteral("note")).toString(), {lat, lon}});
    }
    return list;
}

int PortList::indexAt(const core::LatLon& p) const
{
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        const core::LatLon& q = entries_[i].position;
        if (std::abs(q.lat_deg - p.lat_deg) < 0.005 && std::abs(core::longitudeDifference(q.lon_deg, p.lon_deg)) < 0.005)
            return int(i);
    }
    return -1;
}

int PortList::indexOf(const QString& name) const
{
    for (std::size_t i = 0; i < entries_.size(); ++i)
        if (entries_[i].name.compare(name, Qt::CaseInsensitive) == 0)
            return int(i);
    return -1;
}

} // namespace passage::ui
