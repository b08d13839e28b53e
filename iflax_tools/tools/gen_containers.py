"""`gen-containers`: containers problems (MazeNamo with tall/short containers, bottles and a posture) of a size and
level, as a set with a manifest or one problem on stdout."""

from ._generation import grid_generator

main = grid_generator("gen-containers", "containers", "Generate containers problems: MazeNamo's grids, its light "
                      "boxes replaced by containers and bottles.", "MazeNamo's bands, sizes 8, 10 and 12")

if __name__ == "__main__":
    main()
