# bad input: three bytes on which yaml-cpp 0.7's LoadAll loops, adding documents until memory runs out (found by the fuzzer: 24 GB for a 6.6 kB file; this is its reduction)
# exit: 2
# message: {file}:5:
# message: this is not valid YAML: the parser cannot go on from here
"",
