#include "evmc/physics/force_model.h"
#include "evmc/physics/permeability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

using namespace evmc::physics;

namespace {

// A made-up smooth air-force law; the fit must not depend on what it is.
double fakeAir(double gap_m) { return 4e-7 / std::pow(1 + gap_m / 2e-3, 2.2); }

double trueMu(double i) { return 1400 - 438 * i; }

std::vector<Measurement> synthetic(double noise, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0, 1);
    std::vector<Measurement> rows;
    for (int trial = 1; trial <= 5; ++trial) {
        for (int k = 0; k <= 24; ++k) { // 0 .. 1.2 A at 0.5 mm, like the paper
            const double i = 0.05 * k;
            rows.push_back({i, 0.5e-3, trueMu(i) * i * i * fakeAir(0.5e-3) * (1 + noise * n(rng)), trial, 0});
        }
        for (int k = 1; k <= 40; ++k) { // 0.5 .. 20 mm at 1.2 A
            const double g = 0.5e-3 * k;
            rows.push_back({1.2, g, trueMu(1.2) * 1.44 * fakeAir(g) * (1 + noise * n(rng)), trial, 0});
        }
    }
    return rows;
}

} // namespace

TEST(Calibration, RecoversAKnownMuExactlyWithoutNoise)
{
    const Calibration c = calibrate(synthetic(0, 1), fakeAir, 1);
    ASSERT_FALSE(c.error);
    ASSERT_EQ(c.mu.coefficients.size(), 2u);
    EXPECT_NEAR(c.mu.coefficients[0], 1400, 1e-6);
    EXPECT_NEAR(c.mu.coefficients[1], -438, 1e-6);
    EXPECT_LT(c.rms_residual_N, 1e-15);
    EXPECT_NEAR(c.r_squared, 1, 1e-12);
    for (const auto& e : c.per_current) EXPECT_NEAR(e.mu, trueMu(e.current_A), 1e-6);
}

TEST(Calibration, RecoversAKnownMuFromNoisyData)
{
    const auto rows = synthetic(0.03, 7);
    for (int degree : {1, 2}) {
        const Calibration c = calibrate(rows, fakeAir, degree);
        ASSERT_FALSE(c.error);
        EXPECT_NEAR(c.mu.at(1.2) / trueMu(1.2), 1, 0.02) << "degree " << degree;
        EXPECT_NEAR(c.mu.at(0.6) / trueMu(0.6), 1, 0.05) << "degree " << degree;
        EXPECT_EQ(c.residual_N.size(), rows.size());
        EXPECT_GT(c.r_squared, 0.99);
    }
    // The wrong model (a constant mu) fits worse.
    EXPECT_GT(calibrate(rows, fakeAir, 0).rms_residual_N, calibrate(rows, fakeAir, 1).rms_residual_N);
}

TEST(Calibration, TooFewCurrentsForTheDegree)
{
    std::vector<Measurement> rows{{1.2, 1e-3, 1e-4, 1, 2}, {1.2, 2e-3, 5e-5, 1, 3}};
    const Calibration c = calibrate(rows, fakeAir, 2);
    ASSERT_TRUE(c.error);
    EXPECT_NE(c.error->format().find("at least 3 different non-zero currents"), std::string::npos);
    EXPECT_FALSE(calibrate(rows, fakeAir, 0).error);
}

TEST(MeasurementsCsv, ReadsAnyColumnOrderAndSkipsComments)
{
    const auto f = parseMeasurementsCsv(
        "# synthetic\ntrial,force_N,gap_mm,current_A\n1,0.001,0.5,1.2\n\n2, 0.002 ,1.0,0.6\n", "m.csv");
    ASSERT_TRUE(f.ok());
    ASSERT_EQ(f.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(f.rows[1].gap_m, 1e-3);
    EXPECT_DOUBLE_EQ(f.rows[1].force_N, 0.002);
    EXPECT_EQ(f.rows[1].line, 5);
}

TEST(MeasurementsCsv, ErrorsNameLineColumnAndField)
{
    const auto f = parseMeasurementsCsv(
        "current_A,gap_mm,force_N,trial\n1.2,0.5,0.001,1\n1.2,abc,0.001,1\n1.2,0.5\n-1,0.5,0.1,1\n", "m.csv");
    ASSERT_EQ(f.errors.size(), 3u);
    EXPECT_EQ(f.errors[0].format(), "m.csv:3:2: gap_mm: 'abc' is not a number");
    EXPECT_EQ(f.errors[1].where.line, 4);
    EXPECT_EQ(f.errors[2].where.field, "current_A");
    const auto h = parseMeasurementsCsv("current,gap_mm,force_N,trial\n", "h.csv");
    ASSERT_FALSE(h.errors.empty());
    EXPECT_NE(h.errors[0].format().find("current_A"), std::string::npos);
    EXPECT_FALSE(loadMeasurementsCsv("/nonexistent.csv").ok());
}

TEST(Calibration, TheExampleFileIsLabelledSynthetic)
{
    const std::string path = std::string(EVMC_SOURCE_DIR) + "/resources/measurements/synthetic-force-measurements.csv";
    const auto f = loadMeasurementsCsv(path);
    ASSERT_TRUE(f.ok()) << (f.errors.empty() ? "" : f.errors[0].format());
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    EXPECT_NE(first.find("SYNTHETIC"), std::string::npos);
}

TEST(Calibration, StatedUncertaintiesWeighTheRows)
{
    // mu = 900 at every current; every second row is 30 % high but says it is uncertain (sigma
    // 30 %), the others are exact and say so (sigma 0.1 %). Weighted, the fit follows the precise
    // rows; unweighted, it lands between.
    std::vector<Measurement> rows;
    const auto air = [](double) { return 2e-4; };
    for (int k = 0; k < 16; ++k) {
        Measurement m;
        m.current_A = 0.3 + 0.05 * k;
        m.gap_m = 0.5e-3;
        const double f = 900 * m.current_A * m.current_A * 2e-4;
        m.force_N = k % 2 ? 1.3 * f : f;
        m.sigma_N = k % 2 ? 0.3 * f : 1e-3 * f;
        rows.push_back(m);
    }
    const Calibration weighted = calibrate(rows, air, 0);
    ASSERT_FALSE(weighted.error.has_value());
    EXPECT_NEAR(weighted.mu.at(1.0), 900, 0.01);
    std::vector<Measurement> unstated = rows;
    unstated[3].sigma_N = 0; // one row without its uncertainty: no weights at all
    const Calibration plain = calibrate(unstated, air, 0);
    EXPECT_GT(plain.mu.at(1.0), 1000);
}

TEST(MeasurementsCsv, AnUncertaintyColumnWeighsTheFit)
{
    // mu = 900 at 0.3 .. 1.2 A with a constant air force; the row at 0.6 A reads three times too
    // high. With sigma_N it says it is very uncertain (10 N against 1 uN for the others): the
    // weighted fit keeps to the other rows, the same file without the column is pulled up by it.
    const auto air = [](double) { return 2e-4; };
    std::string with = "current_A,gap_mm,force_N,trial,sigma_N\n", without = "current_A,gap_mm,force_N,trial\n";
    for (int k = 0; k <= 9; ++k) {
        const double i = 0.3 + 0.1 * k;
        const double f = 900 * i * i * 2e-4 * (k == 3 ? 3 : 1);
        const std::string row = std::to_string(i) + ",0.5," + std::to_string(f) + ",1";
        with += row + (k == 3 ? ",10\n" : ",1e-6\n");
        without += row + "\n";
    }
    const auto weighted_file = parseMeasurementsCsv(with, "w.csv"), plain_file = parseMeasurementsCsv(without, "p.csv");
    ASSERT_TRUE(weighted_file.ok()) << (weighted_file.errors.empty() ? "" : weighted_file.errors[0].format());
    ASSERT_TRUE(plain_file.ok());
    EXPECT_DOUBLE_EQ(weighted_file.rows[3].sigma_N, 10);
    EXPECT_EQ(plain_file.rows[3].sigma_N, 0);
    const Calibration weighted = calibrate(weighted_file.rows, air, 0), plain = calibrate(plain_file.rows, air, 0);
    ASSERT_FALSE(weighted.error || plain.error);
    EXPECT_TRUE(weighted.weighted);
    EXPECT_FALSE(plain.weighted);
    // std::to_string keeps 6 decimals: the rows are exact to about 1e-6 relative.
    EXPECT_NEAR(weighted.mu.at(1.0), 900, 0.01);
    // Unweighted, mu = sum F g / sum g^2 with g = I^2 F_air: 900 (1 + 2 * 0.6^4 / sum I^4) = 938.4.
    EXPECT_NEAR(plain.mu.at(1.0), 938.4, 0.1);
    EXPECT_GT(plain.mu.at(1.0), weighted.mu.at(1.0));
}

TEST(MeasurementsCsv, BadUncertaintiesAreRefusedWithFileAndLine)
{
    const auto f = parseMeasurementsCsv("current_A,gap_mm,force_N,trial,sigma_N\n"
                                        "1.2,0.5,0.1,1,0.001\n"
                                        "1.2,0.5,0.1,1,0\n"
                                        "1.2,0.5,0.1,1,-0.002\n"
                                        "1.2,0.5,0.1,1,nan\n"
                                        "1.2,0.5,0.1,1,abc\n"
                                        "1.2,0.5,0.1,1,\n"
                                        "1.2,0.5,0.1,1,inf\n",
                                        "s.csv");
    ASSERT_EQ(f.errors.size(), 6u);
    EXPECT_EQ(f.rows.size(), 1u); // only the good row
    for (std::size_t k = 0; k < f.errors.size(); ++k) {
        EXPECT_EQ(f.errors[k].where.line, int(k) + 3);
        EXPECT_EQ(f.errors[k].where.field, "sigma_N");
        EXPECT_EQ(f.errors[k].where.column, 5);
        EXPECT_EQ(f.errors[k].format().rfind("s.csv:" + std::to_string(k + 3) + ":5: sigma_N:", 0), 0u)
            << f.errors[k].format();
    }
    EXPECT_NE(f.errors[0].format().find("'0'"), std::string::npos) << f.errors[0].format();
}
