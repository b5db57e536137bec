// A content filter for the market topic (docs/market.md): a robot's reader takes offers, awards
// and ownership records from everyone, but bids and declines only when they are addressed to it.
// Every participant registers the factory, so a writer evaluates the filter of each remote
// reader itself (Fast DDS writer-side filtering) and does not send the reader what it would
// throw away. At N = 50 robots with 150 tasks, bids were 87 % of the market samples, each
// delivered to 49 readers of which one needed it.
#pragma once

#include <cstdint>
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace mrp::dds {

inline constexpr const char* kMarketInboxFilterClass = "MRP_MARKET_INBOX";
/// The filter expression: its single parameter is the reading robot's id.
inline constexpr const char* kMarketInboxExpression = "inbox of %0";

/// True if a robot reading the market needs a message of this kind sent to `to`.
bool marketMessageConcerns(std::uint32_t kind, std::uint32_t to, std::uint32_t reader);

class MarketInboxFilterFactory : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression,
                                     const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter) override;
};

}  // namespace mrp::dds
