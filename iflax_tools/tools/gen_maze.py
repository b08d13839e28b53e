"""`gen-maze`: MazeNamo problems of a size and level, as a set with a manifest or one problem on stdout."""

from ._generation import grid_generator

main = grid_generator("gen-maze", "mazenamo", "Generate MazeNamo problems with the published benchmark's distribution "
                      "and levels.", "sizes 8, 10, 12, 15")

if __name__ == "__main__":
    main()
