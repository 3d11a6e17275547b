// What a plugin declares about itself (tx::Info) and what its constructor
// receives (tx::Context): parameters, host services, the environment or
// inputs it works on, and the means to create the plugins it is built from.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "texplore/abi.h"
#include "texplore/sdk/error.hpp"
#include "texplore/sdk/handles.hpp"
#include "texplore/sdk/params.hpp"
#include "texplore/sdk/plugin_choice.hpp"
#include "texplore/sdk/spec.hpp"

namespace tx {

// What `texplore plugins` and `texplore describe` show about a plugin.
//   return tx::Info("my_env", "1.0.0", "What it is; where it departs from the book.",
//                   {tx::param::uint32("size", "5", "Cells per side.")});
struct Info {
  std::string name;
  std::string version;
  std::string description;
  std::vector<ParamDef> params;
  // A stable reverse-DNS id that survives a rename ("com.example.env.my_env").
  // Empty: the SDK derives "<TEXPLORE_PLUGIN_ID_PREFIX>.<kind>.<name>" when
  // that macro is defined (texplore_add_plugin's ID_PREFIX), else none.
  std::string id;
  // Feature ids beyond those the SDK infers from what the class overrides.
  std::vector<std::string> features;

  Info() = default;
  Info(std::string name_, std::string version_, std::string description_,
       std::vector<ParamDef> params_ = {})
      : name(std::move(name_)),
        version(std::move(version_)),
        description(std::move(description_)),
        params(std::move(params_)) {}
  Info& with_id(std::string stable_id) {
    id = std::move(stable_id);
    return *this;
  }
  Info& with_feature(std::string feature) {
    features.push_back(std::move(feature));
    return *this;
  }
};

// Everything a plugin's constructor receives.
class Context {
 public:
  Context(const tx_create_args* args, const std::vector<ParamDef>* schema)
      : args_(args),
        host_(args ? args->host : nullptr),
        params_(host_.params_api(), args ? args->params : nullptr, schema) {
    if (!args) return;
    if (TX_HAS_FIELD(args, tx_create_args, env) && args->env) env_ = spec_from_c(args->env), has_env_ = true;
    if (TX_HAS_FIELD(args, tx_create_args, input_stride) && args->inputs)
      inputs_ = features_from_c(args->inputs, args->num_inputs, args->input_stride);
    else if (TX_HAS_FIELD(args, tx_create_args, num_inputs))
      inputs_.resize(args->num_inputs);
  }

  const Params& params() const { return params_; }
  const Host& host() const { return host_; }
  uint64_t seed() const { return args_ ? args_->seed : 0; }
  std::string instance_name() const {
    return args_ && args_->instance_name ? args_->instance_name : "";
  }
  // Models, planners and explorers: the environment they will act in.
  bool has_env() const { return has_env_; }
  const EnvSpec& env() const {
    if (!has_env_) throw StateError(instance_name() + ": created without an environment spec");
    return env_;
  }
  const tx_env_spec* env_c() const {
    return args_ && TX_HAS_FIELD(args_, tx_create_args, env) ? args_->env : nullptr;
  }
  uint32_t history_length() const {
    return args_ && TX_HAS_FIELD(args_, tx_create_args, history_length) ? args_->history_length : 0;
  }
  // Learners: the inputs they will be trained on.
  const std::vector<Feature>& inputs() const { return inputs_; }
  uint32_t num_inputs() const { return static_cast<uint32_t>(inputs_.size()); }

  // Creates a learner chosen by parameter `key`, written in any form of a
  // plugin choice (plugin_choice.hpp); `overrides` are "key=value" pairs
  // applied on top of its parameters.
  Object create_learner(const std::string& key, const std::vector<Feature>& inputs, uint64_t seed,
                        const std::vector<std::string>& overrides = {}) const {
    return create_plugin(TX_KIND_LEARNER, key, seed, inputs, overrides);
  }

  // Creates an object of any kind chosen by parameter `key`, e.g. the
  // environment a wrapper environment wraps. Models, planners and explorers
  // receive this object's env spec and history length. A `file:` in the
  // choice is loaded through the host first.
  Object create_plugin(tx_kind kind, const std::string& key, uint64_t seed,
                       const std::vector<Feature>& inputs = {},
                       const std::vector<std::string>& overrides = {}) const {
    return create_plugin_seeing_history(kind, key, seed, history_length(), inputs, overrides);
  }

  // As create_plugin, for a model, planner or explorer that is only ever
  // called with the last `history` actions (at most this object's), e.g. a
  // planner wrapped to plan on an MDP without history (mbs passes 0): it
  // then sizes its work for that history, not this object's.
  Object create_plugin_seeing_history(tx_kind kind, const std::string& key, uint64_t seed, uint32_t history,
                                      const std::vector<Feature>& inputs = {},
                                      const std::vector<std::string>& overrides = {}) const {
    if (history > history_length())
      throw InvalidArgument(instance_name() + ": create_plugin_seeing_history: history " + std::to_string(history) +
                            " is longer than this object's " + std::to_string(history_length()));
    const tx_params_api* api = host_.params_api();
    const tx_param_node* n = params_.node(key);
    PluginChoiceText choice;
    if (n == nullptr || api->type(n) == TX_NODE_NULL) choice.name = params_.get_string(key);  // the schema default
    else choice = parse_plugin_choice(api, n);
    // Named by the choice's YAML path, so messages and the resolved
    // configuration point at the place the user wrote it.
    return create_chosen(kind, choice, n, params_.path_of(key), params_.where(key), seed, inputs, overrides, history);
  }

  // Creates the object a plugin choice written at `node` names (any node of
  // this object's parameters, e.g. an item of a list of choices).
  Object create_plugin_at(tx_kind kind, const tx_param_node* node, uint64_t seed,
                          const std::vector<Feature>& inputs = {},
                          const std::vector<std::string>& overrides = {}) const {
    const tx_params_api* api = host_.params_api();
    if (!api || !node) throw InvalidArgument(instance_name() + ": create_plugin_at: no plugin choice given");
    const PluginChoiceText choice = parse_plugin_choice(api, node);
    return create_chosen(kind, choice, node, api->path(node), node_where(api, node), seed, inputs, overrides,
                         history_length());
  }

  // Creates plugin `name` with its default parameters, named `instance`
  // (a YAML path) in messages and the resolved configuration.
  Object create_named(tx_kind kind, const std::string& name, const std::string& instance, uint64_t seed,
                      const std::vector<Feature>& inputs = {}) const {
    PluginChoiceText choice;
    choice.name = name;
    return create_chosen(kind, choice, nullptr, instance, instance, seed, inputs, {}, history_length());
  }

 private:
  Object create_chosen(tx_kind kind, const PluginChoiceText& choice, const tx_param_node* n,
                       const std::string& instance, const std::string& where, uint64_t seed,
                       const std::vector<Feature>& inputs, const std::vector<std::string>& overrides,
                       uint32_t history) const {
    const tx_params_api* api = host_.params_api();
    if (!choice.file.empty()) {
      std::string file = choice.file;
      const std::string folder = file.front() == '/' ? "" : node_folder(api, n);
      if (!folder.empty()) file = folder + "/" + file;
      try {
        host_.load_plugin_file(file);
      } catch (const Error& e) {
        throw Error(e.status(), where + ".file: " + e.what());
      }
    }
    const std::vector<tx_feature_spec> c_inputs = features_to_c(inputs);
    std::vector<const char*> ov;
    for (const auto& o : overrides) ov.push_back(o.c_str());
    tx_create_args a{};
    a.struct_size = sizeof(a);
    a.host = host_.c();
    a.params = choice.params;
    a.seed = seed;
    a.instance_name = instance.c_str();
    a.env = kind == TX_KIND_ENV ? nullptr : env_c();
    a.history_length = history;
    a.num_inputs = static_cast<uint32_t>(c_inputs.size());
    a.inputs = c_inputs.data();
    a.input_stride = sizeof(tx_feature_spec);
    a.overrides = ov.data();
    a.num_overrides = static_cast<uint32_t>(ov.size());
    try {
      return host_.create(kind, choice.name, a);
    } catch (const Error& e) {
      // Parameter and unknown-plugin errors already name their YAML place.
      if (e.status() == TX_ERR_PARAMETER || e.status() == TX_ERR_NOT_FOUND) throw;
      throw Error(e.status(), where + ": " + e.what());
    }
  }

  const tx_create_args* args_;
  Host host_;
  Params params_;
  bool has_env_ = false;
  EnvSpec env_;
  std::vector<Feature> inputs_;
};

}  // namespace tx
