# cmake -DOUT=file.cpp -DHTML=index.html -DJS=viewer.js -P EmbedWeb.cmake: writes the replay
# viewer's page and script as two NUL-terminated byte arrays of playful::sim (kReplayIndexHtml,
# kReplayViewerJs), so that a program carries its viewer wherever it is installed.
function(playful_bytes file var)
  file(READ ${file} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," hex "${hex}")
  set(${var} "${hex}" PARENT_SCOPE)
endfunction()
playful_bytes(${HTML} html)
playful_bytes(${JS} js)
file(WRITE ${OUT}.tmp
     "// generated from web/ by cmake/EmbedWeb.cmake\n"
     "namespace playful::sim {\n"
     "namespace {\n"
     "const char kHtml[] = {${html}0};\n"
     "const char kJs[] = {${js}0};\n"
     "}  // namespace\n"
     "extern const char* const kReplayIndexHtml;\n"
     "extern const char* const kReplayViewerJs;\n"
     "const char* const kReplayIndexHtml = kHtml;\n"
     "const char* const kReplayViewerJs = kJs;\n"
     "}  // namespace playful::sim\n")
# rewritten only when different, so that an unchanged page recompiles nothing
configure_file(${OUT}.tmp ${OUT} COPYONLY)
