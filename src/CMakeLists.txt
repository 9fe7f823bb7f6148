# Dependencies point one way: app -> views -> document -> render -> {fdp, vrml}.
add_subdirectory(sys)
add_subdirectory(vrml)
add_subdirectory(facegen)
add_subdirectory(render)
add_subdirectory(cli)
add_subdirectory(document)
add_subdirectory(views)
add_subdirectory(app)
