# ui/: Qt Widgets over core (owned by the GUI work).
