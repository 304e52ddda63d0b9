name: s
description: no rows
