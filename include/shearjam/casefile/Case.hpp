#pragma once
// A fully resolved case: for every declared key its value as text (defaults filled in) and where
// the value came from. Built and validated by the CaseParser; the typed getters then convert.
// Asking for an undeclared key, or with a getter that does not fit the declared type, is a
// programming error (std::logic_error), never a user error.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shearjam/casefile/Schema.hpp"

namespace shearjam::io {

enum class ValueSource { Default, File, CommandLine };

class Case {
 public:
  // Every key with a default gets it (source Default); every section starts enabled.
  explicit Case(Schema schema, std::string sourceName = {});

  // --- building (used by the parser; values must already be valid, else std::logic_error) ---
  // A non-repeated key takes exactly one value.
  void assign(std::string_view section, std::string_view key, std::vector<std::string> values,
              ValueSource source);
  void setSectionEnabled(std::string_view section, bool enabled);

  // --- typed getters ---
  double real(std::string_view section, std::string_view key) const;     // Real, Integer
  long long integer(std::string_view section, std::string_view key) const;
  bool boolean(std::string_view section, std::string_view key) const;
  // The value's text, for a key of any non-repeated type (Choice and String in particular).
  const std::string& string(std::string_view section, std::string_view key) const;
  std::filesystem::path path(std::string_view section, std::string_view key) const;  // Path, String
  // +inf for "inf". Real, Integer, RealOrInfinity.
  double realOrInfinity(std::string_view section, std::string_view key) const;
  // nullopt for "off", +inf for "inf". OffOrRealOrInfinity (and the types realOrInfinity takes).
  std::optional<double> offOrRealOrInfinity(std::string_view section, std::string_view key) const;
  // The values of a repeated key, in the order given. Real, Integer, RealOrInfinity.
  std::vector<double> reals(std::string_view section, std::string_view key) const;
  // The values' texts, for a key of any type (one element for a non-repeated key).
  const std::vector<std::string>& strings(std::string_view section, std::string_view key) const;

  // Given explicitly (file or --set) rather than defaulted.
  bool isSet(std::string_view section, std::string_view key) const;
  ValueSource source(std::string_view section, std::string_view key) const;
  // False only for a key without default in a disabled section; the getters throw for those.
  bool hasValue(std::string_view section, std::string_view key) const;
  bool sectionEnabled(std::string_view section) const;

  const Schema& schema() const { return *schema_; }
  // The case file's path, or the name given to parseCaseText.
  const std::string& sourceName() const { return sourceName_; }

  // The resolved case as INI text that parses back to a case with the same values. Every value of
  // every enabled section is written, defaults included, so that a run recorded (or resumed)
  // from it does not depend on the defaults of a later version; disabled sections are left out.
  // Written defaults read back as given by the file, so isSet() is the one thing not preserved.
  std::string toIni() const;

  // Same enabled sections and same value texts for every key (sources are not compared).
  bool sameValues(const Case& other) const;

 private:
  struct Entry {
    std::vector<std::string> values;
    ValueSource source = ValueSource::Default;
    bool hasValue = false;
  };

  std::size_t indexOf(std::string_view section, std::string_view key, const char* getter) const;
  // The entry of a declared key that has a value, after checking its type is one of `accepted`.
  const Entry& valueEntry(std::string_view section, std::string_view key, const char* getter,
                          std::initializer_list<ParamType> accepted, bool repeatedWanted) const;

  std::shared_ptr<const Schema> schema_;  // shared so that copies of a case stay cheap
  std::string sourceName_;
  std::vector<Entry> entries_;        // parallel to schema_->parameters()
  std::vector<bool> sectionEnabled_;  // parallel to schema_->sections()
};

}  // namespace shearjam::io
