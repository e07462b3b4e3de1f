# The attacks on `pdbt` that must fail: a mission or tree naming files outside its folder (by an
# absolute path, "..", or from a bare file name), a shell command in `export dot --svg FILE`, a
# floor name that walks out of `sim --svg-out DIR`, and output options replacing the wrong kind
# of thing. Inputs are generated under OUT; the secret files must never be read or echoed.
file(REMOVE_RECURSE ${OUT})
set(m ${OUT}/mission)
file(MAKE_DIRECTORY ${m} ${OUT}/outside)
foreach(f mission.json policies.policy tree.xml world.json)
  file(COPY ${SRC}/specs/house_search/${f} DESTINATION ${m})
endforeach()
file(COPY ${SRC}/specs/house_search/policies.policy DESTINATION ${OUT}/outside)
file(WRITE ${OUT}/outside/secret.policy "s3cret-token\n")
file(READ ${m}/mission.json mission)

function(run expected_rc)
  execute_process(COMMAND ${PDBT} ${ARGN} WORKING_DIRECTORY ${m} OUTPUT_VARIABLE out
                  ERROR_VARIABLE err RESULT_VARIABLE rc)
  set(out "${out}${err}" PARENT_SCOPE)
  if(expected_rc STREQUAL "any")
  elseif(expected_rc STREQUAL "not2")
    if(rc EQUAL 2)
      message(FATAL_ERROR "pdbt ${ARGN}: exit 2\n${out}${err}")
    endif()
  elseif(NOT rc STREQUAL expected_rc)
    message(FATAL_ERROR "pdbt ${ARGN}: exit ${rc}, expected ${expected_rc}\n${out}${err}")
  endif()
endfunction()

function(expect_refusal)
  if(NOT out MATCHES "leaves the folder" OR out MATCHES "s3cret|root:")
    message(FATAL_ERROR "expected a refusal without the file's content:\n${out}")
  endif()
endfunction()

# 1. Paths a mission names, from a bare mission file name.
string(REGEX REPLACE "\"policies\": *\"[^\"]*\"" "\"policies\": \"${OUT}/outside/secret.policy\""
       absolute "${mission}")
file(WRITE ${m}/absolute.json "${absolute}")
run(2 verify absolute.json)
expect_refusal()
string(REGEX REPLACE "\"policies\": *\"[^\"]*\"" "\"policies\": \"../outside/policies.policy\""
       relative "${mission}")
file(WRITE ${m}/relative.json "${relative}")
run(2 lint tree.xml --mission relative.json)
expect_refusal()
run(not2 lint tree.xml --mission relative.json --allow-outside ${OUT}/outside)
# ... and an include of a bare tree file name, directly and through a symlink.
file(WRITE ${m}/evil.xml "<root BTCPP_format=\"4\"><include path=\"../../../../../../../etc/passwd\"/>
<BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>")
run(2 lint evil.xml)
expect_refusal()
file(CREATE_LINK ${OUT}/outside/secret.policy ${m}/link.xml SYMBOLIC)
file(WRITE ${m}/linked.xml "<root BTCPP_format=\"4\"><include path=\"link.xml\"/>
<BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree></root>")
run(2 export dot linked.xml)
expect_refusal()

# 2. No shell: a file name with quotes and a command in it is only a file name.
run(any export dot tree.xml "--svg=x';touch pwned;'.svg")
if(EXISTS ${m}/pwned)
  message(FATAL_ERROR "export dot --svg ran a shell command")
endif()

# 3. A floor name that is a path stays one file inside --svg-out.
file(READ ${m}/world.json world)
string(REPLACE "\"ground\"" "\"../../x\"" world "${world}")
file(WRITE ${m}/world.json "${world}")
run(not2 sim mission.json --svg-out svgs)
if(EXISTS ${OUT}/x.svg OR NOT EXISTS ${m}/svgs/_.._.._x.svg)
  file(GLOB written ${m}/svgs/*)
  message(FATAL_ERROR "a floor name left --svg-out; written: ${written}")
endif()

# 6. Output options refuse to replace the wrong kind of thing, before any work.
run(2 sim mission.json --svg-out mission.json)
run(2 verify mission.json --trace-out svgs)
run(2 mission mission.json --out tree.xml)
run(2 export promela mission.json -o svgs)
