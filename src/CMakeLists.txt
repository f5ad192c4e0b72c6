# Layers, each depending only on the ones before it:
# base -> gridworld -> mdp -> agents -> study -> dataset -> published -> verify -> report -> cli.
add_subdirectory(base)
add_subdirectory(gridworld)
add_subdirectory(mdp)
add_subdirectory(agents)
add_subdirectory(study)
add_subdirectory(dataset)
add_subdirectory(published)
add_subdirectory(verify)
add_subdirectory(report/figures)
add_subdirectory(report)
add_subdirectory(cli)
