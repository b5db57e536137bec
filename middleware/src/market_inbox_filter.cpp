#include "mrp/dds/market_inbox_filter.hpp"

#include <charconv>
#include <cstring>
#include <string_view>

#include "Market.h"
#include "MarketPubSubTypes.h"
#include "mrp/market_node.hpp"

namespace mrp::dds {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

bool marketMessageConcerns(std::uint32_t kind, std::uint32_t to, std::uint32_t reader) {
  const auto k = static_cast<MarketMsgKind>(kind);
  if (k != MarketMsgKind::Bid && k != MarketMsgKind::Decline) return true;
  return to == reader;
}

namespace {

class MarketInboxFilter final : public fdds::IContentFilter {
 public:
  explicit MarketInboxFilter(std::uint32_t reader) : reader_(reader) {}
  void setReader(std::uint32_t reader) { reader_ = reader; }

  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    mrp::msg::MarketMessage m;
    // deserialize() takes a mutable payload but only reads it.
    if (!type_.deserialize(const_cast<SerializedPayload*>(&payload), &m)) {
      return true;  // malformed: not ours to judge, the reader's own checks see it
    }
    return marketMessageConcerns(m.kind(), m.to(), reader_);
  }

 private:
  std::uint32_t reader_;
  mutable mrp::msg::MarketMessagePubSubType type_;
};

}  // namespace

ReturnCode_t MarketInboxFilterFactory::create_content_filter(const char* filter_class_name,
                                                             const char*,
                                                             const fdds::TopicDataType*,
                                                             const char* filter_expression,
                                                             const ParameterSeq& filter_parameters,
                                                             fdds::IContentFilter*& filter) {
  if (std::strcmp(filter_class_name, kMarketInboxFilterClass) != 0 ||
      filter_expression == nullptr || std::strcmp(filter_expression, kMarketInboxExpression) != 0 ||
      filter_parameters.length() != 1)
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  const std::string_view text = filter_parameters[0];
  std::uint32_t reader = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), reader);
  if (error != std::errc() || end != text.data() + text.size())
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  // An update of the parameters comes with the instance this factory made before.
  if (filter != nullptr) {
    static_cast<MarketInboxFilter*>(filter)->setReader(reader);
  } else {
    filter = new MarketInboxFilter(reader);
  }
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t MarketInboxFilterFactory::delete_content_filter(const char*,
                                                             fdds::IContentFilter* filter) {
  delete static_cast<MarketInboxFilter*>(filter);  // only this factory makes them
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace mrp::dds
