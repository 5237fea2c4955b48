#pragma once

#include "ports/PortList.h"
#include "seaway/SeaPassages.h"
#include "voyage/Voyage.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QToolButton>

#include <map>
#include <string>
#include <vector>

namespace passage::ui {

/// The voyage's sea route, as the voyage file's "via" and "sea_route.closed"
/// say it: via-points in order (ports by UN/LOCODE or name, named points of
/// resources/sea/passages.json by id or name) and a checkbox per canal and
/// strait the route may not use. Starts collapsed to one summary line; a
/// voyage with via-points or closures opens it.
class SeaRouteBox : public QGroupBox {
    Q_OBJECT
public:
    explicit SeaRouteBox(const core::PortList& ports, QWidget* parent = nullptr);

    /// Shows a voyage's via-points and closures; emits nothing.
    void setSeaRoute(const std::vector<core::Port>& via, const std::vector<std::string>& closed);
    /// The via-points in order, as core::Voyage::via holds them.
    const std::vector<core::Port>& via() const { return via_; }
    /// The ids ticked, in passages.json order, then ids of the voyage that
    /// passages.json does not know (kept for core to report).
    std::vector<std::string> closed() const;

    /// Appends the via-point the text names: "NLRTM", "Rotterdam",
    /// "Rotterdam (NLRTM)", "cape-horn", "Cape Horn". False (and the box says
    /// why) when it names nothing.
    bool addVia(const QString& text);
    void removeSelectedVia();

    QComboBox* viaInput() const { return input_; }
    QListWidget* viaList() const { return list_; }
    QPushButton* addButton() const { return add_; }
    QPushButton* removeButton() const { return remove_; }
    /// The checkbox of a canal or strait id ("suez", "dover"); null if unknown.
    QCheckBox* closure(const std::string& id) const;
    /// "Via 2 · 1 closed" or "Direct, nothing closed": the collapsed line.
    QString summary() const;
    bool expanded() const;
    void setExpanded(bool expanded);

signals:
    /// A via-point added or removed, or a closure ticked, by the user.
    void edited();

private:
    QWidget* buildViaRow();
    QWidget* buildClosures();
    void refreshList();
    void refreshSummary();

    const core::PortList& ports_;
    const core::SeaPassages* passages_ = nullptr;
    std::vector<core::Port> via_;
    std::vector<std::string> unknownClosed_;
    std::vector<std::pair<std::string, QCheckBox*>> closures_;
    QToolButton* toggle_ = nullptr;
    QWidget* body_ = nullptr;
    QComboBox* input_ = nullptr;
    QListWidget* list_ = nullptr;
    QPushButton* add_ = nullptr;
    QPushButton* remove_ = nullptr;
    QLabel* problem_ = nullptr;
};

/// The canals, straits and named points the window offers: the shipped
/// passages.json, loaded once; null (and `why` set) when it cannot be read.
const core::SeaPassages* shippedSeaPassages(QString* why = nullptr);

} // namespace passage::ui
