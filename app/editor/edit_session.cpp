#include "app/editor/edit_session.hpp"

#include <algorithm>

namespace ptnav::app::editor {

int http_status(EditStatus status) {
  switch (status) {
    case EditStatus::kOk: return 200;
    case EditStatus::kBadRequest: return 400;
    case EditStatus::kNotFound: return 404;
    case EditStatus::kConflict: return 409;
    case EditStatus::kForbidden: return 403;
    case EditStatus::kIoError: return 500;
  }
  return 500;
}

namespace {
bool item_exists(const ScenarioDocument& doc, const std::string& id) {
  for (const auto* v : {&doc.ids().goals, &doc.ids().obstacles, &doc.ids().terrain, &doc.ids().disturbances}) {
    if (std::find(v->begin(), v->end(), id) != v->end()) return true;
  }
  return false;
}
}  // namespace

EditSession::EditSession(ScenarioDocument document) : doc_(std::move(document)) {}

net::ControlHandlers EditSession::handlers() {
  return {[this](const net::EditMessage& m) { return handle(m); }, [this] { return snapshot(); }};
}

void EditSession::add_listener(Listener listener) {
  std::lock_guard lock(m_);
  listeners_.push_back(std::move(listener));
}

void EditSession::set_run_control(RunControl control) {
  std::lock_guard lock(m_);
  run_control_ = std::move(control);
}

void EditSession::set_view_control(ViewControl control) {
  std::lock_guard lock(m_);
  view_control_ = std::move(control);
}

nlohmann::json EditSession::snapshot() const {
  std::lock_guard lock(m_);
  return doc_.to_json();
}

void EditSession::with_document(const std::function<void(ScenarioDocument*)>& f) {
  std::lock_guard lock(m_);
  f(&doc_);
}

net::ControlReply EditSession::handle(const net::EditMessage& message) {
  net::ControlReply reply;
  if (message.op == net::Op::kGet) {
    std::lock_guard lock(m_);
    reply.answer = doc_.to_json();
    reply.answer["ok"] = true;
    return reply;
  }
  if (message.op == net::Op::kRun || message.op == net::Op::kStop || message.op == net::Op::kReset) {
    RunControl control;
    {
      std::lock_guard lock(m_);
      control = run_control_;
    }
    if (!control) {
      reply.http_status = 409;
      reply.answer = {{"ok", false}, {"error", "op: runs are not available in this session"}};
      return reply;
    }
    return control(message);
  }
  if (message.op == net::Op::kSelect || message.op == net::Op::kMeasure) {
    std::lock_guard lock(m_);
    if (message.op == net::Op::kSelect && !message.id.empty() && item_exists(doc_, message.id) == false) {
      reply.http_status = 404;
      reply.answer = {{"ok", false}, {"error", "id: no item '" + message.id + "'"}, {"revision", doc_.revision()}};
      return reply;
    }
    if (view_control_) view_control_(doc_, message);
    reply.answer = {{"ok", true}, {"revision", doc_.revision()}};
    reply.answer["id"] = message.id.empty() ? nlohmann::json(nullptr) : nlohmann::json(message.id);
    if (message.op == net::Op::kSelect) reply.event = nlohmann::json{{"type", "selection"}, {"id", message.id}};
    return reply;
  }
  std::lock_guard lock(m_);
  const EditResult r = doc_.apply(message);
  reply.http_status = http_status(r.status);
  if (r.status != EditStatus::kOk) {
    reply.answer = {{"ok", false}, {"error", r.error}, {"revision", r.revision}};
    return reply;
  }
  reply.answer = {{"ok", true}, {"revision", r.revision}};
  reply.answer["id"] = r.id.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.id);
  if (r.changed || r.saved) {
    nlohmann::json event = doc_.to_json();
    event["type"] = "scenario";
    event["cause"] = {{"op", std::string(net::op_name(message.op))}, {"id", r.id}};
    reply.event = std::move(event);
  }
  if (r.changed) {
    for (const auto& l : listeners_) l(doc_, message);
  }
  return reply;
}

}  // namespace ptnav::app::editor
