#include "map/MapRenderer.h"
#include "map/MapViewport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using passage::core::LatLon;
using namespace passage::ui;

namespace {

std::vector<MapViewport> viewports()
{
    std::vector<MapViewport> out;
    for (ProjectionKind kind : {ProjectionKind::Mercator, ProjectionKind::Equirectangular})
        for (double central : {-170.0, 0.0, 180.0, 150.0})
            for (double scale : {1.0, 4.0, 37.5})
                out.emplace_back(kind, central, LatLon{35.0, central + 10.0}, scale, QSize(800, 500));
    return out;
}

} // namespace

TEST(Projection, MercatorKnownValues)
{
    const MapProjection& m = projectionFor(ProjectionKind::Mercator);
    EXPECT_NEAR(m.y(0.0), 0.0, 1e-12);
    // y(45°) = ln(tan(67.5°)) rad = 50.4987°
    EXPECT_NEAR(m.y(45.0), 50.4987, 1e-3);
    EXPECT_NEAR(m.y(-45.0), -50.4987, 1e-3);
    EXPECT_NEAR(m.y(90.0), m.y(m.maxLatitude_deg()), 1e-12) << "poles are clamped";
    const MapProjection& e = projectionFor(ProjectionKind::Equirectangular);
    EXPECT_DOUBLE_EQ(e.y(37.75), 37.75);
}

TEST(Projection, LatitudeRoundTrip)
{
    for (ProjectionKind kind : {ProjectionKind::Mercator, ProjectionKind::Equirectangular}) {
        const MapProjection& p = projectionFor(kind);
        for (double lat = -85.0; lat <= 85.0; lat += 0.5)
            EXPECT_NEAR(p.latitude_deg(p.y(lat)), lat, 1e-9) << p.name().toStdString() << " at " << lat;
    }
}

TEST(Projection, ScreenGeoRoundTrip)
{
    for (const MapViewport& v : viewports()) {
        for (double lat = -80.0; lat <= 80.0; lat += 7.3) {
            for (double lon = -180.0; lon < 180.0; lon += 11.7) {
                const QPointF s = v.toScreen({lat, lon});
                const LatLon back = v.toGeo(s);
                EXPECT_NEAR(back.lat_deg, lat, 1e-8);
                EXPECT_NEAR(passage::core::longitudeDifference(lon, back.lon_deg), 0.0, 1e-8);
                EXPECT_GE(back.lon_deg, -180.0);
                EXPECT_LT(back.lon_deg, 180.0);
            }
        }
        for (int x = 0; x <= 800; x += 97)
            for (int y = 0; y <= 500; y += 61) {
                const LatLon g = v.toGeoUnwrapped(QPointF(x, y));
                if (std::abs(g.lat_deg) >= v.projection().maxLatitude_deg() - 1e-9)
                    continue;
                const QPointF s = v.toScreenRaw(g.lat_deg, g.lon_deg);
                EXPECT_NEAR(s.x(), x, 1e-6);
                EXPECT_NEAR(s.y(), y, 1e-6);
            }
    }
}

TEST(Projection, PlaneTransformMatchesPointMapping)
{
    for (const MapViewport& v : viewports()) {
        const QTransform t = v.planeToScreen();
        for (double lat : {-60.0, 0.0, 34.8, 61.0})
            for (double lon : {-250.0, -170.0, 0.0, 140.2}) {
                const QPointF a = t.map(v.projection().forward(lat, lon));
                const QPointF b = v.toScreenRaw(lat, lon);
                EXPECT_NEAR(a.x(), b.x(), 1e-6);
                EXPECT_NEAR(a.y(), b.y(), 1e-6);
            }
    }
}

TEST(Projection, ContinuousAcrossTheDateline)
{
    // Central meridian −170°: the Pacific is one piece.
    for (ProjectionKind kind : {ProjectionKind::Mercator, ProjectionKind::Equirectangular}) {
        const MapViewport v(kind, -170.0, {40.0, -170.0}, 5.0, QSize(800, 500));
        const QPointF west = v.toScreen({40.0, 179.9});
        const QPointF east = v.toScreen({40.0, -179.9});
        EXPECT_NEAR(east.x() - west.x(), 0.2 * 5.0, 1e-6) << "no jump at 180°";
        EXPECT_NEAR(east.y(), west.y(), 1e-9);
        // Tokyo is west of San Francisco on screen, and 97.1° apart, not 262.9°.
        const QPointF tokyo = v.toScreen({34.80, 140.20});
        const QPointF sf = v.toScreen({37.75, -122.70});
        EXPECT_LT(tokyo.x(), sf.x());
        EXPECT_NEAR((sf.x() - tokyo.x()) / 5.0, 97.1, 1e-9);
        // A screen point east of 180° reads back as a west longitude.
        const LatLon g = v.toGeo(v.toScreenRaw(40.0, -185.0));
        EXPECT_NEAR(g.lon_deg, 175.0, 1e-9);
        // Moving the pointer across 180° gives a continuous longitude (unwrapped).
        double previous = v.toGeoUnwrapped(QPointF(0, 250)).lon_deg;
        for (int x = 1; x <= 800; ++x) {
            const double lon = v.toGeoUnwrapped(QPointF(x, 250)).lon_deg;
            EXPECT_NEAR(lon - previous, 1.0 / 5.0, 1e-9);
            previous = lon;
        }
    }
}

TEST(Projection, UnwrapPathKeepsStepsBelow180)
{
    const std::vector<LatLon> path = {{35, 140}, {40, 170}, {45, 179.5}, {46, -179.5}, {40, -150}, {37.75, -122.7}};
    const std::vector<LatLon> u = unwrapPath(path, -170.0);
    ASSERT_EQ(u.size(), path.size());
    EXPECT_NEAR(u.front().lon_deg, -220.0, 1e-9);
    for (std::size_t i = 1; i < u.size(); ++i) {
        EXPECT_GT(u[i].lon_deg, u[i - 1].lon_deg);
        EXPECT_LT(u[i].lon_deg - u[i - 1].lon_deg, 180.0);
        EXPECT_NEAR(passage::core::longitudeDifference(path[i].lon_deg, u[i].lon_deg), 0.0, 1e-9);
    }
}

TEST(Projection, WorldCopiesCoverAWideView)
{
    // Zoomed out to 1 px/° on 800 px, a ring at 0…10° E shows up wherever
    // the view reaches it, in each whole turn.
    const MapViewport v(ProjectionKind::Mercator, -170.0, {0.0, -170.0}, 1.0, QSize(800, 500));
    std::vector<double> offsets;
    MapRenderer::forEachWorldCopy(v, 0.0, 10.0, [&](double o) { offsets.push_back(o); });
    ASSERT_EQ(offsets.size(), 2u);
    EXPECT_DOUBLE_EQ(offsets[0], -360.0);
    EXPECT_DOUBLE_EQ(offsets[1], 0.0);
}

TEST(Projection, ZoomKeepsTheAnchorAndPanMoves)
{
    MapViewport v(ProjectionKind::Mercator, -170.0, {40.0, -170.0}, 4.0, QSize(800, 500));
    const QPointF anchor(613.0, 127.0);
    const LatLon before = v.toGeoUnwrapped(anchor);
    v.zoomAt(anchor, 2.5);
    const LatLon after = v.toGeoUnwrapped(anchor);
    EXPECT_NEAR(after.lat_deg, before.lat_deg, 1e-9);
    EXPECT_NEAR(after.lon_deg, before.lon_deg, 1e-9);
    EXPECT_DOUBLE_EQ(v.pixelsPerDegree(), 10.0);
    const QPointF s = v.toScreen({30.0, -160.0});
    v.pan(QPointF(25.0, -14.0));
    const QPointF moved = v.toScreen({30.0, -160.0});
    EXPECT_NEAR(moved.x() - s.x(), 25.0, 1e-6);
    EXPECT_NEAR(moved.y() - s.y(), -14.0, 1e-6);
}

TEST(Projection, FitVoyageShowsTheWholePacificCrossing)
{
    const std::vector<LatLon> path = {{34.80, 140.20}, {48.0, -170.0}, {37.75, -122.70}};
    for (ProjectionKind kind : {ProjectionKind::Mercator, ProjectionKind::Equirectangular}) {
        const MapViewport v = MapViewport::fitVoyage(path, QSize(800, 500), kind);
        EXPECT_DOUBLE_EQ(v.centralMeridian_deg(), -170.0);
        for (const LatLon& p : path) {
            const QPointF s = v.toScreen(p);
            EXPECT_GT(s.x(), 20.0);
            EXPECT_LT(s.x(), 780.0);
            EXPECT_GT(s.y(), 20.0);
            EXPECT_LT(s.y(), 480.0);
        }
    }
}
