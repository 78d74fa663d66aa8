#include "core/synthesis/Normalisation.h"

#include <catch2/catch.hpp>

using namespace twh;

TEST_CASE("normalisation statistics are per dimension") {
  NormalisationBuilder builder(3);
  const std::vector<float> rows = {1, 10, 5, 3, 20, 5, 5, 30, 5, 7, 40, 5};
  builder.add(rows);
  CHECK(builder.count() == 4);
  const Normalisation norm = builder.build();
  CHECK(norm.mean[0] == Approx(4));
  CHECK(norm.mean[1] == Approx(25));
  CHECK(norm.std[0] == Approx(std::sqrt(5.0)));
  CHECK(norm.std[1] == Approx(std::sqrt(125.0)));
  CHECK(norm.mean[2] == Approx(5));
  CHECK(norm.std[2] == 1.0f); // a constant dimension is centred, not blown up

  std::vector<float> data = rows;
  norm.normalise(data);
  double sum = 0, squares = 0;
  for (std::size_t i = 0; i < data.size(); i += 3)
    sum += data[i], squares += data[i] * data[i];
  CHECK(sum == Approx(0).margin(1e-6));
  CHECK(squares / 4 == Approx(1));
  CHECK(data[2] == 0.0f);
  norm.denormalise(data, 3);
  for (std::size_t i = 0; i < data.size(); ++i)
    CHECK(data[i] == Approx(rows[i]));
}

TEST_CASE("denormalise leaves the values past dim() of each row") {
  NormalisationBuilder builder(2);
  builder.add(std::vector<float>{0, 0, 2, 4});
  const Normalisation norm = builder.build();
  std::vector<float> data = {1, 1, 9, -1, -1, 9};
  norm.denormalise(data, 3);
  CHECK(data == std::vector<float>{2, 4, 9, 0, 0, 9});
}

TEST_CASE("an empty builder gives the identity") {
  const Normalisation norm = NormalisationBuilder(2).build();
  CHECK(norm.mean == std::vector<float>{0, 0});
  CHECK(norm.std == std::vector<float>{1, 1});
}
