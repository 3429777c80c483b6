# The include tree every target compiles against: DIR/probebake/<folder> is a link to lib/<folder>
# and DIR/probebake/formats a link to formats/, so that the sources include
# "probebake/core/error.h" exactly as a consumer of the installed package includes
# <probebake/core/error.h> (installed as include/probebake/...). Used by the main build and by
# tests/fuzz's project of its own.
set(PROBEBAKE_MATHS_FOLDERS core image sphere resample sh prefilter)  # probebake::maths
set(PROBEBAKE_BAKER_FOLDERS scene trace transport)                    # probebake::baker
function(probebake_include_tree root dir)
  file(MAKE_DIRECTORY ${dir}/probebake)
  foreach(folder ${PROBEBAKE_MATHS_FOLDERS} ${PROBEBAKE_BAKER_FOLDERS})
    file(CREATE_LINK ${root}/lib/${folder} ${dir}/probebake/${folder} SYMBOLIC)
  endforeach()
  file(CREATE_LINK ${root}/formats ${dir}/probebake/formats SYMBOLIC)
endfunction()
