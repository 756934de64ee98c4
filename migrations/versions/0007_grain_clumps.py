"""grain_clumps: each grain's multi-sphere clump per accuracy and voxel resolution

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-25
"""

from alembic import op
import sqlalchemy as sa


revision = '0007'
down_revision = '0006'
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        'grain_clumps',
        sa.Column('grain_id', sa.String(length=36), nullable=False),
        sa.Column('accuracy_milli', sa.Integer(), nullable=False),
        sa.Column('resolution', sa.Integer(), nullable=False),
        sa.Column('n_spheres', sa.Integer(), nullable=False),
        sa.Column('spheres', sa.LargeBinary(), nullable=False),
        sa.Column('errors', sa.JSON(), nullable=False),
        sa.Column('created_at', sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(['grain_id'], ['grains.id'], ondelete='CASCADE'),
        sa.PrimaryKeyConstraint('grain_id', 'accuracy_milli', 'resolution'),
    )


def downgrade() -> None:
    op.drop_table('grain_clumps')
