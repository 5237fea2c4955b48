#include "window/AppFonts.h"

#include "map/MapStyle.h"

#include <QApplication>
#include <QFont>
#include <QFontDatabase>

namespace passage::ui {

bool installBundledFonts(QString* error)
{
    bool ok = true;
    for (const char* file : {":/passage/fonts/DejaVuSans.ttf", ":/passage/fonts/DejaVuSans-Bold.ttf"}) {
        if (QFontDatabase::addApplicationFont(QString::fromLatin1(file)) < 0) {
            ok = false;
            if (error)
                *error = QStringLiteral("cannot load the bundled font %1").arg(QString::fromLatin1(file));
        }
    }
    QFont font(MapStyle::fontFamily());
    font.setPixelSize(12);
    font.setHintingPreference(QFont::PreferNoHinting);
    QApplication::setFont(font);
    return ok;
}

} // namespace passage::ui
