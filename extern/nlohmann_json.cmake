# nlohmann-json 3 (nlohmann-json3-dev), header only, for run.json and filopodia.json.
if(NOT TARGET ext::nlohmann_json)
  find_package(nlohmann_json 3 REQUIRED)
  add_library(ext::nlohmann_json INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::nlohmann_json INTERFACE nlohmann_json::nlohmann_json)
endif()
