#pragma once
// A first mission for a tree that has none (`pdbt init`): every leaf ID the bindings can name,
// once, with a binding guessed from what the tree and the policy file say about it; the policy
// file's atoms with their dynamics; the built-in properties on; and comment keys ("//", see
// mission_comments.hpp) saying what was guessed and what to edit. The text loads as a mission as it
// is (given that the files it names are where the request says), and verifies.
//
// The guesses: a condition (its TreeNodesModel category, else its <Condition> tag) `reads` the
// policy atom named after it (`IsDoorOpen` or `DoorOpen` reads `doorOpen`; case and separators
// do not count) and otherwise may return SUCCESS or FAILURE; any other leaf may return all three
// statuses, and `performs` the policy action its ID, a port name or a port value mentions as a
// run of words (`ComputePathToPose` mentions `computePath`, `BackUp` mentions `backup`), the
// longest such action when several are mentioned.
#include <string>
#include <vector>

#include "pdbt/bt/document.hpp"
#include "pdbt/bt/tree.hpp"
#include "pdbt/logic/policy_set.hpp"

namespace pdbt::bt {

struct ScaffoldRequest {
  const Document* document = nullptr;  // the tree as loaded, for its TreeNodesModel
  const Tree* tree = nullptr;          // built from `document`
  /// Further node models (e.g. Nav2's nav2_tree_nodes.xml); they count after the document's.
  const std::vector<NodeModel>* models = nullptr;
  const logic::PolicySet* policies = nullptr;  // nullptr: the mission gates nothing
  std::string tree_path;                       // the "tree" value, relative to the mission's folder
  std::string policies_path;                   // the "policies" value; ignored without `policies`
  /// The "main_tree" value (the <BehaviorTree> to run), or empty to leave the key out. The
  /// caller has checked that the document defines it and set `document`'s main tree to it.
  std::string main_tree;
};

/// What the scaffold says about one leaf ID.
struct LeafGuess {
  std::string id;
  bool condition = false;
  std::string category_source;  // "TreeNodesModel", "<Condition> tag", ... (for the comment)
  std::string reads;            // the atom it reads, or empty
  std::string performs;         // the action it performs, or empty
};

/// The guesses, one per bindable leaf ID, in the tree's pre-order.
std::vector<LeafGuess> guess_leaves(const ScaffoldRequest& request);

/// The mission file's text (JSON, two-space indentation, one binding per line).
std::string scaffold_mission(const ScaffoldRequest& request);

/// The words of an identifier, lower-cased: camelCase, PascalCase, digits and any other
/// character separate them ("ComputePathToPose" -> compute path to pose, "XMLFile" -> xml file).
std::vector<std::string> identifier_words(const std::string& text);

}  // namespace pdbt::bt
