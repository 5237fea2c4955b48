// Coordinates as charts write them: parsed and formatted both ways.

#include "util/CoordinateText.h"

#include <gtest/gtest.h>

#include <cmath>

using passage::core::CoordinateAxis;
using passage::core::formatCoordinate;
using passage::core::formatCoordinateDegreesMinutes;
using passage::core::parseCoordinate;

namespace {

double lon(const char* text)
{
    std::string why;
    const auto v = parseCoordinate(text, CoordinateAxis::Longitude, &why);
    EXPECT_TRUE(v.has_value()) << text << ": " << why;
    return v.value_or(std::nan(""));
}

double lat(const char* text)
{
    std::string why;
    const auto v = parseCoordinate(text, CoordinateAxis::Latitude, &why);
    EXPECT_TRUE(v.has_value()) << text << ": " << why;
    return v.value_or(std::nan(""));
}

std::string refusal(const char* text, CoordinateAxis axis)
{
    std::string why;
    EXPECT_FALSE(parseCoordinate(text, axis, &why).has_value()) << text;
    return why;
}

} // namespace

TEST(CoordinateText, ReadsTheFormsOfTheIssue)
{
    // 146°10.2′ W = -(146 + 10.2/60) = -146.17 exactly.
    EXPECT_DOUBLE_EQ(lon("146°10.2′ W"), -146.17);
    EXPECT_DOUBLE_EQ(lon("146.17 W"), -146.17);
    EXPECT_DOUBLE_EQ(lon("-146.17"), -146.17);
    EXPECT_DOUBLE_EQ(lon("146.17W"), -146.17);
    EXPECT_DOUBLE_EQ(lon("W 146.17"), -146.17);
    EXPECT_DOUBLE_EQ(lon("146 10.2 w"), -146.17);
    EXPECT_DOUBLE_EQ(lon("146°10'12\" W"), -146.17);   // 10′12″ = 10.2′
    EXPECT_DOUBLE_EQ(lon("140.2° E"), 140.2);
    EXPECT_DOUBLE_EQ(lon("+140.2"), 140.2);
    EXPECT_DOUBLE_EQ(lat("34°48′ N"), 34.8);
    EXPECT_DOUBLE_EQ(lat("33.5 S"), -33.5);
    EXPECT_DOUBLE_EQ(lat("0"), 0.0);
}

TEST(CoordinateText, RefusesWithTheReason)
{
    EXPECT_NE(refusal("34.8 E", CoordinateAxis::Latitude).find("not a hemisphere of a latitude"), std::string::npos);
    EXPECT_NE(refusal("146 N", CoordinateAxis::Longitude).find("not a hemisphere of a longitude"), std::string::npos);
    EXPECT_NE(refusal("-146.17 W", CoordinateAxis::Longitude).find("a sign and a hemisphere"), std::string::npos);
    EXPECT_NE(refusal("146 60 W", CoordinateAxis::Longitude).find("minutes must be below 60"), std::string::npos);
    EXPECT_NE(refusal("146.5 10 W", CoordinateAxis::Longitude).find("only the last"), std::string::npos);
    EXPECT_NE(refusal("95", CoordinateAxis::Latitude).find("outside 90° S to 90° N"), std::string::npos);
    EXPECT_NE(refusal("180.5 E", CoordinateAxis::Longitude).find("outside 180° W to 180° E"), std::string::npos);
    EXPECT_NE(refusal("abc", CoordinateAxis::Longitude).find("neither a number"), std::string::npos);
    EXPECT_NE(refusal("", CoordinateAxis::Longitude).find("expected degrees"), std::string::npos);
    EXPECT_NE(refusal("1 2 3 4", CoordinateAxis::Longitude).find("expected degrees"), std::string::npos);
}

TEST(CoordinateText, FormatsWithTheHemisphereAndReadsBack)
{
    EXPECT_EQ(formatCoordinate(-146.17, CoordinateAxis::Longitude), "146.17° W");
    EXPECT_EQ(formatCoordinate(34.8, CoordinateAxis::Latitude), "34.80° N");
    EXPECT_EQ(formatCoordinate(-0.00001, CoordinateAxis::Latitude), "0.00° N") << "rounds to zero: no S";
    EXPECT_EQ(formatCoordinate(140.23456, CoordinateAxis::Longitude), "140.2346° E");
    EXPECT_EQ(formatCoordinate(190.0, CoordinateAxis::Longitude), "170.00° W");
    EXPECT_EQ(formatCoordinateDegreesMinutes(-146.17, CoordinateAxis::Longitude), "146°10.20′ W");
    EXPECT_EQ(formatCoordinateDegreesMinutes(35.99999, CoordinateAxis::Latitude), "36°0.00′ N");
    for (double v : {-179.9999, -146.17, -0.5, 0.0, 12.3456, 179.25}) {
        EXPECT_DOUBLE_EQ(lon(formatCoordinate(v, CoordinateAxis::Longitude).c_str()), v);
        EXPECT_NEAR(lon(formatCoordinateDegreesMinutes(v, CoordinateAxis::Longitude).c_str()), v, 0.005 / 60.0 + 1e-12);
    }
    for (double v : {-89.5, -33.8688, 0.25, 34.8})
        EXPECT_DOUBLE_EQ(lat(formatCoordinate(v, CoordinateAxis::Latitude).c_str()), v);
}
