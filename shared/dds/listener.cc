#include "shared/dds/listener.h"

#include <utility>

namespace handpick::dds {
namespace {

void OnReaderDeadline(dds_entity_t, const dds_requested_deadline_missed_status_t status,
                      void* arg) {
  static_cast<const ReaderEvents*>(arg)->deadline_missed(status);
}
void OnLivelinessChanged(dds_entity_t, const dds_liveliness_changed_status_t status, void* arg) {
  static_cast<const ReaderEvents*>(arg)->liveliness_changed(status);
}
void OnSubscriptionMatched(dds_entity_t, const dds_subscription_matched_status_t status,
                           void* arg) {
  static_cast<const ReaderEvents*>(arg)->subscription_matched(status);
}
void OnRequestedIncompatible(dds_entity_t, const dds_requested_incompatible_qos_status_t status,
                             void* arg) {
  static_cast<const ReaderEvents*>(arg)->incompatible_qos(status);
}
void OnOfferedIncompatible(dds_entity_t, const dds_offered_incompatible_qos_status_t status,
                           void* arg) {
  static_cast<const WriterEvents*>(arg)->incompatible_qos(status);
}
void OnDataAvailable(dds_entity_t, void* arg) {
  static_cast<const ReaderEvents*>(arg)->data_available();
}
void OnPublicationMatched(dds_entity_t, const dds_publication_matched_status_t status, void* arg) {
  static_cast<const WriterEvents*>(arg)->publication_matched(status);
}
void OnWriterDeadline(dds_entity_t, const dds_offered_deadline_missed_status_t status, void* arg) {
  static_cast<const WriterEvents*>(arg)->deadline_missed(status);
}
void OnLivelinessLost(dds_entity_t, const dds_liveliness_lost_status_t status, void* arg) {
  static_cast<const WriterEvents*>(arg)->liveliness_lost(status);
}

}  // namespace

Listener Listener::ForReader(const ReaderEvents* events) {
  if (events == nullptr || events->empty()) return Listener(nullptr);
  void* arg = const_cast<ReaderEvents*>(events);
  dds_listener_t* l = dds_create_listener(arg);
  if (events->deadline_missed) dds_lset_requested_deadline_missed(l, OnReaderDeadline);
  if (events->liveliness_changed) dds_lset_liveliness_changed(l, OnLivelinessChanged);
  if (events->subscription_matched) dds_lset_subscription_matched(l, OnSubscriptionMatched);
  if (events->incompatible_qos) dds_lset_requested_incompatible_qos(l, OnRequestedIncompatible);
  if (events->data_available) dds_lset_data_available(l, OnDataAvailable);
  return Listener(l);
}

Listener Listener::ForWriter(const WriterEvents* events) {
  if (events == nullptr || events->empty()) return Listener(nullptr);
  void* arg = const_cast<WriterEvents*>(events);
  dds_listener_t* l = dds_create_listener(arg);
  if (events->publication_matched) dds_lset_publication_matched(l, OnPublicationMatched);
  if (events->deadline_missed) dds_lset_offered_deadline_missed(l, OnWriterDeadline);
  if (events->liveliness_lost) dds_lset_liveliness_lost(l, OnLivelinessLost);
  if (events->incompatible_qos) dds_lset_offered_incompatible_qos(l, OnOfferedIncompatible);
  return Listener(l);
}

Listener::~Listener() {
  if (listener_ != nullptr) dds_delete_listener(listener_);
}

Listener::Listener(Listener&& other) noexcept
    : listener_(std::exchange(other.listener_, nullptr)) {}

}  // namespace handpick::dds
