# Warnings for agarre's own targets (not for third-party headers, which are SYSTEM).
function(agarre_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(AGARRE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
