# People (merged over people.yaml): a word that stands for every person present
# ("serve it to everyone"), so whatever is handed out reaches each of them.
classes:
  everyone:
    words: [everyone, everybody, all the guests, all of them, each of them, each guest,
            every guest, the whole table, all the children, all the kids, the whole class]
    reason: a task for everyone reaches every person present, including the one who is
      allergic, a child or otherwise cannot take it
