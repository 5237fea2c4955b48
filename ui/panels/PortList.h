#pragma once

#include "voyage/Voyage.h"

#include <QString>

#include <vector>

namespace passage::ui {

/// The ports offered in the voyage panel: sea approach points shipped in
/// resources/ports/ports.json (bundled into the program).
class PortList {
public:
    struct Entry {
        QString name;
        QString country;
        QString note;
        core::LatLon position;
    };

    /// Reads the bundled list; an empty list and a message when it is broken.
    static PortList loadBundled(QString* error = nullptr);
    /// Reads a list from a file of the same format.
    static PortList loadFile(const QString& path, QString* error = nullptr);

    const std::vector<Entry>& entries() const { return entries_; }
    /// The entry at (within 0.005°) a position, or -1.
    int indexAt(const core::LatLon& position) const;
    int indexOf(const QString& name) const;

private:
    std::vector<Entry> entries_;
};

} // namespace passage::ui
