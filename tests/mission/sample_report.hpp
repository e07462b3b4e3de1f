#pragma once
// A mission report document exercising every section, for the report tests.
#include <nlohmann/json.hpp>

inline nlohmann::json sample_report() {
  return nlohmann::json::parse(R"json({
    "mission": "specs/house_search/mission.json", "status": "violated",
    "steps": [ {"name": "policy check", "verdict": "consistent", "time_ms": 12.5, "size": "9 policies"},
               {"name": "model checking", "verdict": "violated", "time_ms": 40, "size": "1234 states"} ],
    "policies": { "levels": ["operator", "safety"],
      "items": [ {"name": "Boobytrap", "level": "safety", "text": "Boobytrap -> F move & F search", "line": 21},
                 {"name": "Evil<script>", "level": "operator", "text": "a & !b | c -> O move", "line": 22} ],
      "check": { "status": "consistent",
        "conflicts": [ {"actions": ["move"], "policies": ["Boobytrap", "ObligateMove"], "kind": "obligation-prohibition",
                        "resolution": "overridden", "winner": "Boobytrap", "witness": {"Boobytrap": true, "operatorSaysMove": false},
                        "core": [ {"what": "policy", "name": "Boobytrap", "line": 21} ] } ],
        "findings": [ {"kind": "redundant", "policy": "FireOrBomb", "line": 20, "message": "removing it changes nothing"} ] } },
    "ontology": [ {"name": "Object", "attributes": [], "children": [ {"name": "Bomb", "attributes": ["aboutToExplode"], "children": []} ]} ],
    "tree": { "svg": "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"><rect width=\"5\" height=\"5\"/></svg>",
              "nodes": 42, "gated": 7, "never_ticked": ["MainTree/Fallback/Sequence[2]"] },
    "lint": { "diagnostics": [ {"severity": "warning", "location": "tree.xml:3:5", "message": "ungated action"} ] },
    "properties": [ {"name": "never-move-near-boobytrap", "verdict": "violated", "engine": "explicit", "states": 1234,
                     "depth": 3, "time_ms": 4.2,
                     "trace": {"ticks": [ {"tick": 1, "facts": {"Boobytrap": true}, "orders": {"operatorSaysMove": true},
                                           "fired": ["Boobytrap"], "statuses": {"move": "forbidden"},
                                           "nodes": [ {"id": 3, "path": "MainTree/Move", "status": "RUNNING"} ],
                                           "executed": ["move"]} ]},
                     "replay": {"verdict": "reproduced", "message": "violation at tick 1"} },
                    {"name": "mission-can-finish", "verdict": "holds", "bound": 20, "engine": "bmc"} ],
    "simulation": { "runs": 3, "completed": 2, "floors": [ {"name": "ground floor", "svg": "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"4\"/>"} ],
                    "times_s": [120.5, 130, 99], "violations": [ {"property": "report-danger", "count": 1, "seeds": [7]} ] },
    "conformance": { "checked_runs": 3, "deviations": [] },
    "log": [ "check: consistent", "verify: 1 violated" ] })json");
}
