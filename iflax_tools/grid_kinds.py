"""The object kinds of the grid domains (MazeNamo, containers, SokoMindPlus), one name each.

`scene` writes them into PDDL (a kind's facts) and `render` reads them back out of PDDL (the predicate that
marks a kind) to draw a board: both use these names and this table.
"""

WALL, EMPTY = "wall", "empty"
HEAVY, LIGHT, BOX = "heavy_box", "light_box", "box"  # MazeNamo's two box kinds; SokoMindPlus's boxes
TALL, SHORT, BOTTLE = "tall_container", "short_container", "bottle"  # the containers domain

# Reading PDDL: an obstacle with none of these predicates is a wall; a later match wins (a bottle is short, and a
# bottle).
KIND_PREDICATES = (("isHeavy", HEAVY), ("isLight", LIGHT), ("isBox", BOX), ("isShort", SHORT), ("isTall", TALL),
                   ("isBottle", BOTTLE))

# Writing PDDL: the unary facts of a scene's object kind in the containers domain (MazeNamo: heavy boxes only).
FACTS = {
    HEAVY: ("isHeavy", "isMoveable", "isSupport"),
    TALL: ("isContainer", "isTall", "isMoveable", "isSupport"),
    SHORT: ("isContainer", "isShort", "isMoveable", "isSupport"),
    BOTTLE: ("isBottle", "isShort", "isMoveable"),
}
