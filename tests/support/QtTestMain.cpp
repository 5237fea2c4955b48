// main() for the GUI tests: a QApplication (offscreen unless told
// otherwise, also when CTest lists the tests at build time) with the
// bundled font, then GoogleTest.

#include "window/AppFonts.h"

#include <QApplication>
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("passage-tests"));
    QApplication::setApplicationName(QStringLiteral("passage-tests"));
    passage::ui::installBundledFonts();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
