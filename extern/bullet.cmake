# Bullet 3.24 in double precision (libbullet-dev, libbullet-extras-dev). pkg-config's
# bullet-float64 carries -DBT_USE_DOUBLE_PRECISION; mixing that define with the float libraries
# fails at link time, which is the point. The world importer (for .bullet obstacle files) comes
# from the extras package. Used in public headers (the proximity layer takes btCollisionObject).
if(NOT TARGET ext::bullet)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FILOSIM_BULLET REQUIRED IMPORTED_TARGET bullet-float64)
  find_library(FILOSIM_BULLET_WORLD_IMPORTER BulletWorldImporter-float64 REQUIRED)
  find_library(FILOSIM_BULLET_FILE_LOADER BulletFileLoader-float64 REQUIRED)
  add_library(ext::bullet INTERFACE IMPORTED GLOBAL)
  target_link_libraries(ext::bullet INTERFACE PkgConfig::FILOSIM_BULLET
                        ${FILOSIM_BULLET_WORLD_IMPORTER} ${FILOSIM_BULLET_FILE_LOADER})
  # The world importer's headers live beside Bullet's own (pkg-config lists only include/bullet).
  target_include_directories(ext::bullet INTERFACE /usr/include/bullet/BulletWorldImporter)
endif()
